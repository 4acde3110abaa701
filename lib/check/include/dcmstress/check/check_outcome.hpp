#pragma once
/// @file
/// The outcome of comparing one bin or row of a result with its baseline,
/// and all outcomes as a JUnit XML report for CI.

#include <string>
#include <vector>

namespace dcmstress::check {

struct CheckOutcome {
  std::string kind = "recovery";  ///< recovery | max_push (the JUnit classname)
  std::string name;               ///< the bin or the row
  bool passed = true;
  std::string message;  ///< the values compared
};

/// The outcomes as JUnit XML (one testsuite, one testcase per bin or row, classname = kind).
std::string junit_xml(const std::vector<CheckOutcome>& outcomes, const std::string& suite);

}  // namespace dcmstress::check
