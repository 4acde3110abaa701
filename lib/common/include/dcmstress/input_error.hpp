#pragma once
/// @file
/// The one exception type for bad user input (files, CLI values, configs).
/// The CLI maps it to exit status 2; its message names the file, the line or
/// key, and what is allowed.

#include <stdexcept>
#include <string>

namespace dcmstress {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dcmstress
