// The max-push bisection on fake recovery predicates (no Bullet): the
// bracket meets the tolerance, both censored ends, a non-monotonic
// recovery, the trial sequence, and stopping.

#include <catch2/catch.hpp>

#include <vector>

#include "dcmstress/maxpush/max_push_search.hpp"

using namespace dcmstress::maxpush;

namespace {

/// A trial recovering below `threshold`, recording the impulses it was asked.
ImpulseTrial below(double threshold, std::vector<double>& asked) {
  return [threshold, &asked](double impulse) -> std::optional<bool> {
    asked.push_back(impulse);
    return impulse < threshold;
  };
}

}  // namespace

TEST_CASE("a monotone recovery is bracketed to the tolerance", "[max_push_search]") {
  for (const double tolerance : {0.1, 0.5, 3.0}) {
    for (const double threshold : {1.2, 17.0, 23.3, 64.9}) {
      std::vector<double> asked;
      const auto r = search_max_push(ImpulseRange{1.0, 65.0, tolerance}, below(threshold, asked));
      INFO("tolerance " << tolerance << ", threshold " << threshold);
      REQUIRE(r);
      CHECK(r->censoring == Censoring::None);
      CHECK(r->max_recovered < threshold);
      REQUIRE(r->min_fell);
      CHECK(*r->min_fell >= threshold);
      CHECK(*r->min_fell - r->max_recovered <= tolerance);
      CHECK(*r->min_fell - r->max_recovered > tolerance / 2.0);  // no more halvings than needed
      CHECK(r->episodes == asked.size());
    }
  }
  std::vector<double> asked;
  const auto r = search_max_push(ImpulseRange{1.0, 65.0, 0.5}, below(23.3, asked));
  CHECK(asked == std::vector<double>{1, 65, 33, 17, 25, 21, 23, 24, 23.5});
  CHECK(r->max_recovered == 23.0);
  CHECK(*r->min_fell == 23.5);
}

TEST_CASE("censored below when min falls, above when max recovers", "[max_push_search]") {
  std::vector<double> asked;
  const auto low = search_max_push(ImpulseRange{2.0, 40.0, 0.5}, below(1.0, asked));
  REQUIRE(low);
  CHECK(low->censoring == Censoring::Below);
  CHECK(low->max_recovered == 0.0);
  CHECK(low->min_fell == 2.0);
  CHECK(low->episodes == 1);
  CHECK(to_string(low->censoring) == "below");

  asked.clear();
  const auto high = search_max_push(ImpulseRange{2.0, 40.0, 0.5}, below(50.0, asked));
  REQUIRE(high);
  CHECK(high->censoring == Censoring::Above);
  CHECK(high->max_recovered == 40.0);
  CHECK_FALSE(high->min_fell);
  CHECK(high->episodes == 2);
  CHECK(asked == std::vector<double>{2, 40});
}

TEST_CASE("a non-monotonic recovery gives one recovering-to-falling transition", "[max_push_search]") {
  // Recovers below 10 N s and again in a pocket [30, 40): the first midpoint (33) lands in the pocket.
  const auto recovers = [](double j) { return j < 10.0 || (j >= 30.0 && j < 40.0); };
  std::vector<double> asked;
  const auto r = search_max_push(ImpulseRange{1.0, 65.0, 0.5}, [&](double j) -> std::optional<bool> {
    asked.push_back(j);
    return recovers(j);
  });
  REQUIRE(r);
  REQUIRE(r->min_fell);
  CHECK(recovers(r->max_recovered));
  CHECK_FALSE(recovers(*r->min_fell));
  CHECK(*r->min_fell - r->max_recovered <= 0.5);
  CHECK(r->max_recovered >= 39.0);  // the pocket's edge, not the 10 N s one
  CHECK(asked.at(2) == 33.0);
}

TEST_CASE("a trial asking to stop ends the search without a result", "[max_push_search]") {
  int calls = 0;
  const auto r = search_max_push(ImpulseRange{1.0, 65.0, 0.5}, [&](double j) -> std::optional<bool> {
    if (++calls == 4) return std::nullopt;
    return j < 20.0;
  });
  CHECK_FALSE(r);
  CHECK(calls == 4);
}
