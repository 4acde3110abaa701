#pragma once
/// @file
/// A command that ends with its own exit status: 130 when it was
/// interrupted with its work kept, 3 when `check` found a regression. The
/// CLI prints the message and exits with the status.

#include <stdexcept>
#include <string>

namespace dcmstress {

class ExitStatus : public std::runtime_error {
 public:
  ExitStatus(int status, const std::string& message) : std::runtime_error(message), status_(status) {}
  int status() const noexcept { return status_; }

 private:
  int status_;
};

}  // namespace dcmstress
