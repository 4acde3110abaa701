// Integration tests (ctest label `sim`): the push of the seed paper's Fig. 5
// (0.05 s into a right-stance single support, lasting 0.1 s, 0.15 m steps at
// T_SS/T_DS = 0.5/0.1 s) at impulses where the ankle strategy alone falls and
// ankle + stepping recovers, and the indicators that tell the two apart.

#include <catch2/catch.hpp>

#include "dcmstress/episode/run_episode.hpp"
#include "episode_fixture.hpp"

using namespace dcmstress;
using episode::Outcome;

namespace {

episode::EpisodeResult pushed(control::Stepping stepping, double direction_deg, double impulse) {
  episode::EpisodeSpec spec;
  spec.gait.steps = 10;
  spec.gait.step_length = 0.15;
  spec.t_ss = 0.5;
  spec.t_ds = 0.1;
  spec.strategy.stepping = stepping;
  episode::Push push;
  push.force.at = {3, dcm::Support::Single, 0.05};  // footstep 3 is a right foot
  push.force.direction_deg = direction_deg;
  push.force.impulse = impulse;
  push.force.duration = 0.1;
  spec.push = push;
  return episode::run_episode(test::toro(), spec);
}

void check_stepping_saves(double direction_deg, double impulse) {
  const episode::EpisodeResult ankle = pushed(control::Stepping::Off, direction_deg, impulse);
  const episode::EpisodeResult stepping = pushed(control::Stepping::SingleAndDouble, direction_deg, impulse);
  INFO("ankle: " << ankle.reason << ", ankle+stepping: " << stepping.reason);
  CHECK(ankle.outcome == Outcome::Fell);
  CHECK(stepping.outcome == Outcome::Recovered);
  CHECK(stepping.max_step_adjustment > 0.1);
  CHECK(ankle.max_step_adjustment == 0.0);
  // The indicators: the recovery took moved footsteps and some time; the fall
  // tilted the torso far more than the recovery did and has no time to recover.
  const episode::Indicators& saved = stepping.indicators;
  CHECK(saved.recovery_steps >= 1);
  CHECK(ankle.indicators.recovery_steps == 0);
  REQUIRE(saved.time_to_recover);
  CHECK(*saved.time_to_recover > 0.1);
  CHECK(*saved.time_to_recover < stepping.end_time);
  CHECK_FALSE(ankle.indicators.time_to_recover);
  CHECK(*saved.max_torso_tilt < *ankle.indicators.max_torso_tilt);
  CHECK(*saved.max_torso_tilt < 0.5);
  CHECK(*saved.joint_work > 100.0);
  CHECK(*saved.peak_torque_fraction > 0.2);
  CHECK(*saved.peak_torque_fraction <= 1.0);
  CHECK(*saved.min_cop_margin > -0.01);
}

}  // namespace

TEST_CASE("a 28 N s backward push fells ankle and not ankle+stepping", "[episode][push][sim]") {
  check_stepping_saves(180.0, 28.0);
}

TEST_CASE("a 16 N s push to the left fells ankle and not ankle+stepping", "[episode][push][sim]") {
  check_stepping_saves(90.0, 16.0);
}
