#pragma once
/// @file
/// Test helper: runs the built dcmstress binary (path in DCMSTRESS_EXE) with
/// arguments, or any shell command, capturing its exit status, stdout and stderr.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace dcmstress::test {

struct CliResult {
  int status = -1;
  std::string out;
  std::string err;
};

/// A scratch directory of this test process, removed when it exits.
inline const std::filesystem::path& scratch_dir() {
  struct Scratch {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("dcmstress-cli-" + std::to_string(::getpid()));
    Scratch() { std::filesystem::create_directories(path); }
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Scratch scratch;
  return scratch.path;
}

/// Writes text to a file in the scratch directory; returns its path.
inline std::string write_file(const std::string& name, const std::string& text) {
  const auto path = scratch_dir() / name;
  std::ofstream(path) << text;
  return path.string();
}

/// Runs a shell command line, capturing its exit status, stdout and stderr.
inline CliResult run_shell(const std::string& command_line) {
  const auto err_path = scratch_dir() / "stderr.txt";
  const std::string command = command_line + " 2>'" + err_path.string() + "'";
  CliResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) {
    return result;
  }
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) {
    result.out.append(buffer, n);
  }
  const int raw = ::pclose(pipe);
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream err(err_path);
  std::ostringstream text;
  text << err.rdbuf();
  result.err = text.str();
  return result;
}

/// Runs `dcmstress ARGS` (ARGS as one shell-quoted string).
inline CliResult run_cli(const std::string& args) {
  return run_shell(std::string("'") + DCMSTRESS_EXE + "' " + args);
}

}  // namespace dcmstress::test
