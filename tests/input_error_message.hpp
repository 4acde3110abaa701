#pragma once
/// @file
/// Test helper: the message of the dcmstress::InputError a callable throws.

#include <catch2/catch.hpp>

#include <string>

#include "dcmstress/input_error.hpp"

namespace dcmstress::test {

/// The message of the InputError that f throws; fails the test when f throws none.
template <class F>
std::string input_error_message(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("no InputError thrown");
  return {};
}

}  // namespace dcmstress::test
