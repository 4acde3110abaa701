#pragma once
/// @file
/// Test support: what a piece of code writes to stderr (file descriptor 2,
/// so both std::cerr and fprintf(stderr, ...)), captured by pointing the
/// descriptor at a file in the scratch folder for the duration of the call.
/// Header-only; needs dcmstress::test_cli (scratch_dir, read_file).

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "dcmstress/test/cli_runner.hpp"

namespace dcmstress::test {

/// Everything f() writes to stderr; stderr is restored even if f throws.
/// Returns "" when stderr cannot be redirected (and f is not called then).
template <class F>
std::string captured_stderr(F&& f) {
  const std::filesystem::path file = scratch_dir() / "captured_stderr.txt";
  std::cerr.flush();
  std::fflush(stderr);
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return {};
  struct Restore {
    int saved = ::dup(STDERR_FILENO);
    ~Restore() {
      std::cerr.flush();
      std::fflush(stderr);
      if (saved >= 0) {
        ::dup2(saved, STDERR_FILENO);
        ::close(saved);
      }
    }
  };
  {
    const Restore restore;
    if (restore.saved < 0) {
      ::close(fd);
      return {};
    }
    ::dup2(fd, STDERR_FILENO);
    ::close(fd);
    f();
  }
  return read_file(file);
}

}  // namespace dcmstress::test
