// Integration tests (ctest label `sim`): TORO stands and walks in Bullet under
// the full controller stack.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "dcmstress/episode/run_episode.hpp"
#include "walk_check.hpp"

using dcmstress::episode::EpisodeObserver;
using dcmstress::episode::EpisodeResult;
using dcmstress::episode::EpisodeSpec;
using dcmstress::episode::Outcome;
using dcmstress::episode::run_episode;
using dcmstress::episode::TickRecord;
using dcmstress::test::toro;
using dcmstress::test::walk;
using dcmstress::test::walk_failures;

namespace {

/// CoM positions at the first and the last tick of the standing phase.
struct CoMDrift : EpisodeObserver {
  double until = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Constant(NAN), last = Eigen::Vector3d::Constant(NAN);
  void on_tick(const TickRecord& r) override {
    if (r.t > until) return;
    if (!first.allFinite()) first = r.control->p_W_com;
    last = r.control->p_W_com;
  }
};

}  // namespace

TEST_CASE("TORO stands 10 s with a CoM drift under 5 mm", "[episode][sim]") {
  // The DCM reference leaves the rest point in anticipation of the walk in
  // its last second before it, so the walk starts well after the 10 s.
  EpisodeSpec spec = walk(1, 0.0, 0.5, 0.1);
  spec.stand_time = 12.0;
  CoMDrift drift;
  drift.until = 10.0;
  const EpisodeResult r = run_episode(toro(), spec, &drift);
  REQUIRE(r.outcome == Outcome::Recovered);
  INFO("drift " << (drift.last - drift.first).norm());
  CHECK((drift.last - drift.first).norm() < 0.005);
}

TEST_CASE("TORO walks 20 steps of 0.15 m at T_SS/T_DS = 0.5/0.1 s", "[episode][sim]") {
  CHECK(walk_failures(walk(20, 0.15, 0.5, 0.1)) == "");
}

TEST_CASE("TORO walks 20 steps of 0.15 m at T_SS/T_DS = 0.7/0.2 s", "[episode][sim]") {
  CHECK(walk_failures(walk(20, 0.15, 0.7, 0.2)) == "");
}

TEST_CASE("TORO walks 10 steps backward", "[episode][sim]") { CHECK(walk_failures(walk(10, -0.1, 0.7, 0.2)) == ""); }

TEST_CASE("TORO walks 10 steps sideways", "[episode][sim]") {
  EpisodeSpec spec = walk(10, 0.0, 0.7, 0.2);
  spec.gait.step_lateral = 0.1;
  CHECK(walk_failures(spec) == "");
}

TEST_CASE("TORO turns 90 degrees in 9 steps", "[episode][sim]") {
  EpisodeSpec spec = walk(9, 0.0, 0.7, 0.2);
  spec.gait.turn = std::numbers::pi / 18.0;
  CHECK(walk_failures(spec) == "");
}
