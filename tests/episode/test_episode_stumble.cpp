// Integration test (ctest label `sim`): stumble recovery (seed paper section
// V). A backward force on the swing foot late in the right-stance single
// support of step 3 (0.15 m steps at T_SS/T_DS = 0.5/0.1 s) holds the foot
// back, so that it lands 6 cm short of its target. With the VRP waypoint
// following the swing-foot error the robot walks on; without it, the DCM
// reference still assumes the planned footstep and the robot falls.
// The ankle strategy alone, so that the footstep adjustment of the stepping
// strategy does not mask the effect.

#include <catch2/catch.hpp>

#include <algorithm>

#include "dcmstress/episode/run_episode.hpp"
#include "episode_fixture.hpp"

using namespace dcmstress;
using episode::Outcome;

namespace {

episode::EpisodeResult stumbled(bool stumble_recovery) {
  episode::EpisodeSpec spec;
  spec.gait.steps = 10;
  spec.gait.step_length = 0.15;
  spec.t_ss = 0.5;
  spec.t_ds = 0.1;
  spec.strategy.stepping = control::Stepping::Off;
  spec.strategy.stumble_recovery = stumble_recovery;
  episode::SwingDisturbance disturbance;
  disturbance.force.at = {3, dcm::Support::Single, 0.30};  // the left foot swings to footstep 4
  disturbance.force.direction_deg = 180.0;
  disturbance.force.impulse = 24.0;
  disturbance.force.duration = 0.1;
  spec.swing_disturbance = disturbance;
  return episode::run_episode(test::toro(), spec);
}

/// m, landed minus target in x of footstep 4 (the disturbed one).
double touchdown_error_x(const episode::EpisodeResult& r) {
  const auto td = std::find_if(r.touchdowns.begin(), r.touchdowns.end(), [](const auto& t) { return t.footstep == 4; });
  REQUIRE(td != r.touchdowns.end());
  return td->p_W_landed.x() - td->p_W_target.x();
}

}  // namespace

TEST_CASE("a swing foot held back 6 cm: stumble recovery walks on, without it TORO falls",
          "[episode][stumble][sim]") {
  const episode::EpisodeResult on = stumbled(true);
  const episode::EpisodeResult off = stumbled(false);
  INFO("on: " << on.reason << ", off: " << off.reason);
  CHECK(touchdown_error_x(on) < -0.055);
  CHECK(touchdown_error_x(off) < -0.055);
  REQUIRE(on.swing_touchdown_error_x);
  CHECK(*on.swing_touchdown_error_x == Approx(touchdown_error_x(on)).margin(1e-3));
  CHECK(on.outcome == Outcome::Recovered);
  CHECK(on.steps_completed == 11);
  CHECK(off.outcome == Outcome::Fell);
}
