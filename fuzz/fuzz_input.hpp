#pragma once
/// @file
/// The shared part of the libFuzzer targets: the input as text, a parser
/// run on it, and the one outcome allowed besides success: an InputError
/// (bad input, exit status 2). Anything else escaping (another exception, a
/// crash, a sanitizer report, a leak) is a finding.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "dcmstress/input_error.hpp"

namespace dcmstress::fuzz {

/// The fuzzer's bytes as a string.
inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Runs `parse`, accepting an InputError.
template <class F>
int accept_input_errors(F parse) {
  try {
    parse();
  } catch (const InputError&) {
  }
  return 0;
}

/// A file of this process holding `text`, for parsers that read files (rewritten on each call).
inline std::filesystem::path as_file(const std::string& text, const char* name) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("dcmstress-fuzz-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
  return file;
}

}  // namespace dcmstress::fuzz
