#pragma once
/// @file
/// Max pushes (max_push.csv of `max-push`) against a baseline: a row
/// (strategy x direction x push timing) regresses when its max_recovered is
/// below the baseline's by more than the allowed drop: the push tolerance if
/// given, else the larger of twice the baseline's search tolerance and 10 %
/// of the baseline's value (a bisection is exact only to its tolerance, and
/// one impulse more or less can flip an outcome). A baseline row missing
/// from the results fails too. Censored rows compare like the others
/// (max_recovered is 0 below the range, the range's max above it).
/// Columns are found by their names in the header.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dcmstress/check/check_outcome.hpp"

namespace dcmstress::check {

/// One row of a max_push.csv.
struct PushRow {
  std::string key;             ///< strategy, direction_deg, step, support, offset as written
  double max_recovered = 0.0;  ///< N s
  double tolerance = 0.0;      ///< N s, of the search
};

/// Whether a file's first line is the header of a max_push.csv (it names the
/// key columns, max_recovered and tolerance).
bool is_max_push_csv(const std::filesystem::path& file);

/// The rows of a max_push.csv.
/// @throws dcmstress::InputError naming the file and line.
std::vector<PushRow> read_max_push_csv(const std::filesystem::path& file);

/// Compares every baseline row with the results; `push_tolerance` (N s) overrides the default allowed drop.
std::vector<CheckOutcome> check_max_pushes(const std::vector<PushRow>& results, const std::vector<PushRow>& baseline,
                                           std::optional<double> push_tolerance);

}  // namespace dcmstress::check
