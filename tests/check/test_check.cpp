// dcmstress check: a bin regresses only beyond both the tolerance and its
// own 95 % interval; a max push only beyond its allowed drop; missing bins
// and rows fail; JUnit XML counts the failures.

#include <catch2/catch.hpp>

#include "dcmstress/check/push_check.hpp"
#include "dcmstress/check/rate_check.hpp"

using namespace dcmstress::check;

namespace {

RateRow row(const std::string& key, std::size_t n, std::size_t recovered, double ci_high) {
  return RateRow{key, n, recovered, n ? static_cast<double>(recovered) / static_cast<double>(n) : 0.0, ci_high};
}

}  // namespace

TEST_CASE("regressions need a drop beyond the tolerance and the interval", "[check]") {
  const std::vector<RateRow> baseline{row("ankle,90,90,10,10", 20, 18, 0.97), row("ankle,180,180,10,10", 20, 18, 0.97),
                                      row("ankle,270,270,10,10", 20, 10, 0.7), row("ankle,0,0,10,10", 20, 20, 1.0)};
  const std::vector<RateRow> results{row("ankle,90,90,10,10", 20, 17, 0.95),    // within tolerance
                                     row("ankle,180,180,10,10", 4, 3, 0.954),   // 0.15 lower, but few episodes
                                     row("ankle,270,270,10,10", 20, 2, 0.30)};  // regressed
  const auto outcomes = check_rates(results, baseline, 0.1);
  REQUIRE(outcomes.size() == 4);
  CHECK(outcomes[0].passed);
  CHECK(outcomes[1].passed);
  CHECK_FALSE(outcomes[2].passed);
  CHECK_FALSE(outcomes[3].passed);
  CHECK_THAT(outcomes[3].message, Catch::Matchers::Contains("missing from the results"));
  const std::string xml = junit_xml(outcomes, "nightly");
  CHECK_THAT(xml, Catch::Matchers::Contains("<testsuite name=\"nightly\" tests=\"4\" failures=\"2\">"));
  CHECK_THAT(xml, Catch::Matchers::Contains(
                      "<testcase classname=\"recovery\" name=\"ankle,270,270,10,10\"><failure message=\"rate 0.100"));
}

TEST_CASE("a max push regresses beyond max(2 x search tolerance, 10 %) or the given drop", "[check]") {
  const std::vector<PushRow> baseline{{"ankle,180,3,SS,0.05", 20.0, 0.5},  // allowed drop 2 (10 %)
                                      {"ankle,90,3,SS,0.05", 4.0, 0.5},    // allowed drop 1 (2 x tolerance)
                                      {"ankle,0,3,SS,0.05", 30.0, 0.5},
                                      {"ankle,270,3,SS,0.05", 10.0, 0.5}};
  const std::vector<PushRow> results{{"ankle,180,3,SS,0.05", 18.0, 0.5},  // just within
                                     {"ankle,90,3,SS,0.05", 2.5, 0.5},    // 1.5 lower: regressed
                                     {"ankle,0,3,SS,0.05", 40.0, 0.5}};   // better
  const auto outcomes = check_max_pushes(results, baseline, std::nullopt);
  REQUIRE(outcomes.size() == 4);
  CHECK(outcomes[0].passed);
  CHECK_FALSE(outcomes[1].passed);
  CHECK(outcomes[2].passed);
  CHECK_FALSE(outcomes[3].passed);
  CHECK_THAT(outcomes[1].message,
             Catch::Matchers::Contains("max recovered 2.5 N s, baseline 4 N s, allowed drop 1 N s"));
  CHECK_THAT(outcomes[3].message, Catch::Matchers::Contains("missing from the results"));
  const auto strict = check_max_pushes(results, baseline, 1.0);
  CHECK_FALSE(strict[0].passed);
  CHECK_FALSE(strict[1].passed);
  const std::string xml = junit_xml(outcomes, "nightly");
  CHECK_THAT(xml, Catch::Matchers::Contains(
                      "<testcase classname=\"max_push\" name=\"ankle,90,3,SS,0.05\"><failure message="));
}
