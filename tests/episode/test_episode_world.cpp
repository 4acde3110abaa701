// Integration test (ctest label `sim`, Bullet): the unseen world of an
// episode acts on TORO while its controller plans a flat rigid ground and the
// URDF's robot. A slippery ground (friction 0.1) makes a loaded sole slide
// where 0.9 holds it; a 3 cm step up under footstep 4 makes that foot land
// early and short; a 15 kg payload on the torso raises the DCM error over the
// nominal walk (it falls: the controller assumes the URDF's mass); a 4 cm
// obstacle across the swing to footstep 4 trips the foot. The ankle strategy
// alone, so that no footstep adjustment hides the effect, but for the
// obstacle: with the ankle strategy TORO falls 12 ms before that footstep's
// scheduled touchdown, so no landing is recorded; the stepping strategy
// keeps it up until the landing. A sensing latency fells TORO under a push it
// survives without one.

#include <catch2/catch.hpp>

#include <cmath>

#include "dcmstress/episode/run_episode.hpp"
#include "episode_fixture.hpp"

using namespace dcmstress;
using episode::Outcome;

namespace {

episode::EpisodeSpec walk() {
  episode::EpisodeSpec spec;
  spec.gait.steps = 8;
  spec.strategy.stepping = control::Stepping::Off;
  return spec;
}

episode::EpisodeResult run(const episode::EpisodeSpec& spec) { return episode::run_episode(test::toro(), spec); }

}  // namespace

TEST_CASE("friction 0.1 makes a loaded sole slide, 0.9 holds it", "[episode][world][sim]") {
  episode::EpisodeSpec spec = walk();
  spec.ground.friction = 0.9;
  const episode::EpisodeResult grip = run(spec);
  spec.ground.friction = 0.1;
  const episode::EpisodeResult slip = run(spec);
  REQUIRE(grip.indicators.max_foot_slip);
  REQUIRE(slip.indicators.max_foot_slip);
  INFO("0.9: " << grip.reason << ", slip " << *grip.indicators.max_foot_slip << " m; 0.1: " << slip.reason << ", slip "
               << *slip.indicators.max_foot_slip << " m");
  CHECK(grip.outcome == Outcome::Recovered);
  CHECK(*grip.indicators.max_foot_slip < 0.002);
  CHECK(*slip.indicators.max_foot_slip > 0.02);
  // The default world measures nothing new.
  CHECK_FALSE(run(walk()).indicators.max_foot_slip);
}

TEST_CASE("a 3 cm step up under footstep 4 makes that foot land early and short", "[episode][world][sim]") {
  episode::EpisodeSpec spec = walk();
  spec.ground.step_height = 0.03;
  const episode::EpisodeResult r = run(spec);
  REQUIRE(r.indicators.touchdown_advance);
  REQUIRE(r.swing_touchdown_error_x);
  INFO(r.reason << ": advance " << *r.indicators.touchdown_advance << " s, error x " << *r.swing_touchdown_error_x
                << " m");
  CHECK(*r.indicators.touchdown_advance >= 0.02);
  CHECK(*r.swing_touchdown_error_x < -0.01);
}

TEST_CASE("a 15 kg payload on the torso raises the RMS DCM error over the nominal walk", "[episode][world][sim]") {
  episode::EpisodeSpec spec = walk();
  const episode::EpisodeResult nominal = run(spec);
  spec.model.payload_mass = 15.0;
  spec.model.payload_point = Eigen::Vector3d(0.1, 0.0, 0.2);
  const episode::EpisodeResult loaded = run(spec);
  INFO("nominal " << nominal.rms_dcm_error << " m, payload " << loaded.rms_dcm_error << " m (" << loaded.reason << ")");
  CHECK(loaded.rms_dcm_error >= nominal.rms_dcm_error + 0.001);
}

TEST_CASE("a 4 cm obstacle across the swing to footstep 4 trips the foot", "[episode][world][sim]") {
  episode::EpisodeSpec spec = walk();
  spec.strategy.stepping = control::Stepping::SingleAndDouble;
  spec.obstacle.height = 0.04;
  const episode::EpisodeResult r = run(spec);
  REQUIRE(r.swing_touchdown_error_x);
  INFO(r.reason << ": error x " << *r.swing_touchdown_error_x << " m");
  CHECK(std::abs(*r.swing_touchdown_error_x) >= 0.05);
}

TEST_CASE("sensing latency: the 18 N s backward push TORO survives at 0 ms fells it at 10 and 20 ms",
          "[episode][world][sim]") {
  const auto pushed = [](double latency, double impulse) {
    episode::EpisodeSpec spec;
    spec.strategy.stepping = control::Stepping::Off;
    spec.sensing.latency = latency;
    if (impulse > 0.0) {
      episode::Push push;
      push.force.at = {3, dcm::Support::Single, 0.05};
      push.force.direction_deg = 180.0;
      push.force.impulse = impulse;
      spec.push = push;
    }
    return run(spec);
  };
  CHECK(pushed(0.0, 18.0).outcome == Outcome::Recovered);
  // 10 ms: the walk alone is kept, the push is not.
  CHECK(pushed(0.01, 0.0).outcome == Outcome::Recovered);
  CHECK(pushed(0.01, 18.0).outcome == Outcome::Fell);
  // 20 ms: it falls to the push (and, measured, already without it: pelvis_low at 3.71 s).
  CHECK(pushed(0.02, 18.0).outcome == Outcome::Fell);
}
