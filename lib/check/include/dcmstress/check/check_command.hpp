#pragma once
/// @file
/// `dcmstress check`: the recovery rates and the max pushes of a campaign's
/// results against a baseline of the same campaign (rate_check.hpp,
/// push_check.hpp), for nightly CI.

#include <optional>
#include <ostream>
#include <string>

namespace dcmstress::check {

struct CheckRequest {
  std::string dir;                       ///< output folder of run, merge or max-push
  std::string baseline;                  ///< a folder holding recovery.csv and/or max_push.csv, or one such file
  std::string junit;                     ///< JUnit XML file to write, or empty
  double tolerance = 0.1;                ///< allowed drop of a bin's recovery rate, in [0, 1]
  std::optional<double> push_tolerance;  ///< N s, allowed drop of a max push (default: see push_check.hpp)
};

/// Compares, prints every regression and the counts to `report`, writes the JUnit file if asked.
/// @throws dcmstress::InputError for bad options or files, dcmstress::ExitStatus 3 on a regression.
void check_command(const CheckRequest& request, std::ostream& report);

}  // namespace dcmstress::check
