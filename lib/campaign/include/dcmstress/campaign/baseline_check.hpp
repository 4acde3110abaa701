#pragma once
/// @file
/// `dcmstress check`: a campaign's results against a baseline of the same
/// campaign.
///
/// Recovery rates (recovery.csv of `run`): a bin (strategy x table bin)
/// regresses when its rate is below the baseline's by more than the
/// tolerance AND the upper end of its Wilson 95 % interval is below the
/// baseline's rate too (so that the noise of a few episodes is not a
/// regression); a bin of the baseline missing from the results fails as well.
///
/// Max pushes (max_push.csv of `max-push`): a row (strategy x direction x
/// push timing) regresses when its max_recovered is below the baseline's by
/// more than the allowed drop: the push tolerance if given, else the larger
/// of twice the baseline's search tolerance and 10 % of the baseline's value
/// (a bisection is exact only to its tolerance, and one impulse more or less
/// can flip an outcome). A baseline row missing from the results fails too.
/// Censored rows compare like the others (max_recovered is 0 below the
/// range, the range's max above it).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace dcmstress::campaign {

/// One row of a recovery.csv.
struct RateRow {
  std::string key;  ///< strategy and bins as written ("ankle,90,90,10,10")
  std::size_t n = 0, recovered = 0;
  double rate = 0.0, ci_high = 1.0;
};

/// The rows of a recovery.csv (`header` receives its header line).
/// @throws dcmstress::InputError naming the file and line.
std::vector<RateRow> read_recovery_csv(const std::filesystem::path& file, std::string& header);

struct CheckOutcome {
  std::string kind = "recovery";  ///< recovery | max_push (the JUnit classname)
  std::string name;     ///< the bin or the row
  bool passed = true;
  std::string message;  ///< the rates compared
};

/// Compares every baseline bin with the results; `tolerance` is a difference of rates in [0, 1].
std::vector<CheckOutcome> check_rates(const std::vector<RateRow>& results, const std::vector<RateRow>& baseline,
                                      double tolerance);

/// One row of a max_push.csv.
struct PushRow {
  std::string key;             ///< strategy, direction_deg, step, support, offset as written
  double max_recovered = 0.0;  ///< N s
  double tolerance = 0.0;      ///< N s, of the search
};

/// Whether a file's first line is the header of a max_push.csv.
bool is_max_push_csv(const std::filesystem::path& file);

/// The rows of a max_push.csv.
/// @throws dcmstress::InputError naming the file and line.
std::vector<PushRow> read_max_push_csv(const std::filesystem::path& file);

/// Compares every baseline row with the results; `push_tolerance` (N s) overrides the default allowed drop.
std::vector<CheckOutcome> check_max_pushes(const std::vector<PushRow>& results, const std::vector<PushRow>& baseline,
                                           std::optional<double> push_tolerance);

/// The outcomes as JUnit XML (one testsuite, one testcase per bin or row, classname = kind).
std::string junit_xml(const std::vector<CheckOutcome>& outcomes, const std::string& suite);

}  // namespace dcmstress::campaign
