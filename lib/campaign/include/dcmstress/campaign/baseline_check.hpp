#pragma once
/// @file
/// `dcmstress check`: the recovery rates of a campaign's results against a
/// baseline recovery.csv of the same campaign. A bin (strategy x table bin)
/// regresses when its rate is below the baseline's by more than the
/// tolerance AND the upper end of its Wilson 95 % interval is below the
/// baseline's rate too (so that the noise of a few episodes is not a
/// regression); a bin of the baseline missing from the results fails as well.

#include <cstddef>
#include <filesystem>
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
  std::string name;     ///< the bin
  bool passed = true;
  std::string message;  ///< the rates compared
};

/// Compares every baseline bin with the results; `tolerance` is a difference of rates in [0, 1].
std::vector<CheckOutcome> check_rates(const std::vector<RateRow>& results, const std::vector<RateRow>& baseline,
                                      double tolerance);

/// The outcomes as JUnit XML (one testsuite, one testcase per bin).
std::string junit_xml(const std::vector<CheckOutcome>& outcomes, const std::string& suite);

}  // namespace dcmstress::campaign
