// The episode meter on synthetic ticks: the largest and RMS DCM error (the
// RMS over the walk only), the judgement's hold rule, the time to recover
// (back under the bound for good, from the first perturbation's start) and
// the recovery steps (touchdowns after an adjustment above 1 cm).

#include <catch2/catch.hpp>

#include <cmath>

#include "episode_meter.hpp"

using namespace dcmstress::episode;
using dcmstress::control::Touchdown;

namespace {

constexpr double kDt = 0.001;

struct Fixture {
  EpisodeSpec spec;
  EpisodeTimeline timeline;
  Fixture() {
    spec.termination.dcm_error_bound = 0.05;
    spec.termination.hold_time = 0.5;
    timeline.walk_start = 1.0;
    timeline.walk_end = 3.0;
    timeline.push = {{1.5, 1.6}};
  }
};

/// Ticks from t0 to t1 (exclusive) with DCM error e (from the plan and the
/// reference alike) and adjustment dp; a touchdown on the last tick if asked.
double run(EpisodeMeter& meter, EpisodeResult& result, double t0, double t1, double e, double dp = 0.0,
           bool touchdown_at_end = false) {
  const long n = std::lround((t1 - t0) / kDt);
  double t = t0;
  for (long k = 0; k < n; ++k) {
    t = t0 + static_cast<double>(k) * kDt;
    std::optional<Touchdown> td;
    if (touchdown_at_end && k + 1 == n) td = Touchdown{};
    meter.tick(t, Eigen::Vector3d(e, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector2d(dp, 0),
               td, result);
  }
  return t;
}

}  // namespace

TEST_CASE("the DCM error: largest over the episode, RMS over the walk", "[episode_meter]") {
  Fixture f;
  EpisodeMeter meter(f.spec, f.timeline);
  EpisodeResult result;
  run(meter, result, 0.0, 1.0, 0.5);   // standing: counts for the largest, not for the RMS
  run(meter, result, 1.0, 2.0, 0.03);  // half the walk at 3 cm
  run(meter, result, 2.0, 3.0, 0.04);  // the other half at 4 cm
  result.outcome = Outcome::Fell;
  meter.finish(result);
  CHECK(result.max_dcm_error == 0.5);
  CHECK(result.rms_dcm_error == Approx(std::sqrt((0.03 * 0.03 + 0.04 * 0.04) / 2.0)).epsilon(1e-3));
  CHECK_FALSE(result.indicators.time_to_recover);  // it fell
}

TEST_CASE("settled after hold_time under the bound; the time to recover ends when it is back for good",
          "[episode_meter]") {
  Fixture f;
  EpisodeMeter meter(f.spec, f.timeline);
  EpisodeResult result;
  run(meter, result, 0.0, 1.7, 0.01);
  run(meter, result, 1.7, 1.8, 0.08);  // over the bound
  run(meter, result, 1.8, 1.9, 0.02);
  double t = run(meter, result, 1.9, 2.0, 0.06);  // over again: the first return does not count
  CHECK_FALSE(meter.settled(t + 0.4));
  t = run(meter, result, 2.0, 3.0, 0.01);
  CHECK(meter.settled(t));
  CHECK_FALSE(meter.settled(2.0 + 0.499 - kDt));
  result.outcome = Outcome::Recovered;
  meter.finish(result);
  REQUIRE(result.indicators.time_to_recover);
  CHECK(*result.indicators.time_to_recover == Approx(2.0 - 1.5).margin(1e-9));  // push starts at 1.5 s
}

TEST_CASE("the time to recover is 0 when the error never left the bound, none without a perturbation",
          "[episode_meter]") {
  Fixture f;
  {
    EpisodeMeter meter(f.spec, f.timeline);
    EpisodeResult result;
    run(meter, result, 0.0, 3.0, 0.049);
    result.outcome = Outcome::Recovered;
    meter.finish(result);
    CHECK(result.indicators.time_to_recover == 0.0);
  }
  {
    f.timeline.push.reset();
    EpisodeMeter meter(f.spec, f.timeline);
    EpisodeResult result;
    run(meter, result, 0.0, 3.0, 0.01);
    result.outcome = Outcome::Recovered;
    meter.finish(result);
    CHECK_FALSE(result.indicators.time_to_recover);
  }
  {
    f.timeline.disturbance = {{2.2, 2.3}};  // the swing-foot disturbance is the first perturbation now
    EpisodeMeter meter(f.spec, f.timeline);
    EpisodeResult result;
    run(meter, result, 0.0, 2.4, 0.01);
    run(meter, result, 2.4, 2.5, 0.2);
    run(meter, result, 2.5, 3.5, 0.0);
    result.outcome = Outcome::Recovered;
    meter.finish(result);
    CHECK(*result.indicators.time_to_recover == Approx(0.3).margin(1e-9));
  }
}

TEST_CASE("a recovery step is a touchdown after an adjustment of more than 1 cm", "[episode_meter]") {
  Fixture f;
  EpisodeMeter meter(f.spec, f.timeline);
  EpisodeResult result;
  run(meter, result, 0.0, 1.5, 0.0, 0.0, true);    // no adjustment
  run(meter, result, 1.5, 1.6, 0.0, 0.03);         // a 3 cm adjustment ...
  run(meter, result, 1.6, 2.0, 0.0, 0.0, true);    // ... whose footstep lands here
  run(meter, result, 2.0, 2.5, 0.0, 0.009, true);  // 9 mm: not a recovery step
  run(meter, result, 2.5, 3.0, 0.0, 0.011, true);
  CHECK(result.steps_completed == 4);
  CHECK(result.touchdowns.size() == 4);
  CHECK(result.indicators.recovery_steps == 2);
  CHECK(result.max_step_adjustment == 0.03);
}
