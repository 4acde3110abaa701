// Integration tests (ctest label `gaits`): TORO walks the gait envelope the
// whole-body controller is built for, 20 steps of each gait under each
// whole-body controller (inverse-dynamics and qp): no fall, every touchdown
// within 2 cm, DCM RMS under 1.5 cm (walk_failures in walk_check.hpp names
// what missed). ctest runs
// each case as a test of its own (tests/episode/CMakeLists.txt).

#include <catch2/catch.hpp>

#include <numbers>

#include "walk_check.hpp"

using dcmstress::test::walk;
using dcmstress::test::walk_failures;

namespace {

/// The spec under each whole-body controller in turn (a GENERATE).
dcmstress::episode::EpisodeSpec under_each_controller(dcmstress::episode::EpisodeSpec spec) {
  spec.controller = GENERATE(dcmstress::control::WholeBodyKind::InverseDynamics, dcmstress::control::WholeBodyKind::Qp);
  return spec;
}

}  // namespace

TEST_CASE("TORO walks 20 steps of 0.30 m at T_SS/T_DS = 0.5/0.1 s", "[gaits][long]") {
  const auto spec = under_each_controller(walk(20, 0.30, 0.5, 0.1));
  INFO(dcmstress::control::to_string(*spec.controller));
  CHECK(walk_failures(spec) == "");
}

TEST_CASE("TORO walks 20 steps of 0.35 m at T_SS/T_DS = 0.7/0.2 s", "[gaits][longer]") {
  const auto spec = under_each_controller(walk(20, 0.35, 0.7, 0.2));
  INFO(dcmstress::control::to_string(*spec.controller));
  CHECK(walk_failures(spec) == "");
}

TEST_CASE("TORO walks 20 steps of 0.25 m backward at T_SS/T_DS = 0.5/0.1 s", "[gaits][backward]") {
  const auto spec = under_each_controller(walk(20, -0.25, 0.5, 0.1));
  INFO(dcmstress::control::to_string(*spec.controller));
  CHECK(walk_failures(spec) == "");
}

TEST_CASE("TORO walks 20 steps of 0.15 m at T_SS/T_DS = 0.3/0.05 s", "[gaits][fast]") {
  const auto spec = under_each_controller(walk(20, 0.15, 0.3, 0.05));
  INFO(dcmstress::control::to_string(*spec.controller));
  CHECK(walk_failures(spec) == "");
}

TEST_CASE("TORO walks 20 steps of 0.20 m sideways at T_SS/T_DS = 0.5/0.1 s", "[gaits][lateral]") {
  auto spec = under_each_controller(walk(20, 0.0, 0.5, 0.1));
  INFO(dcmstress::control::to_string(*spec.controller));
  spec.gait.step_lateral = 0.20;
  CHECK(walk_failures(spec) == "");
}

TEST_CASE("TORO turns 30 degrees a step for 20 steps at T_SS/T_DS = 0.5/0.1 s", "[gaits][turning]") {
  auto spec = under_each_controller(walk(20, 0.0, 0.5, 0.1));
  INFO(dcmstress::control::to_string(*spec.controller));
  spec.gait.turn = std::numbers::pi / 6.0;
  CHECK(walk_failures(spec) == "");
}
