// Integration tests (ctest label `gaits`): TORO walks the gait envelope the
// whole-body controller is built for, 20 steps of each gait: no fall, every
// touchdown within 2 cm, DCM RMS under 1.5 cm (walk_check.hpp). ctest runs
// each case as a test of its own (tests/episode/CMakeLists.txt).

#include <catch2/catch.hpp>

#include <numbers>

#include "walk_check.hpp"

using dcmstress::test::check_walk;
using dcmstress::test::walk;

TEST_CASE("TORO walks 20 steps of 0.30 m at T_SS/T_DS = 0.5/0.1 s", "[gaits][long]") {
  check_walk(walk(20, 0.30, 0.5, 0.1));
}

TEST_CASE("TORO walks 20 steps of 0.35 m at T_SS/T_DS = 0.7/0.2 s", "[gaits][longer]") {
  check_walk(walk(20, 0.35, 0.7, 0.2));
}

TEST_CASE("TORO walks 20 steps of 0.25 m backward at T_SS/T_DS = 0.5/0.1 s", "[gaits][backward]") {
  check_walk(walk(20, -0.25, 0.5, 0.1));
}

TEST_CASE("TORO walks 20 steps of 0.15 m at T_SS/T_DS = 0.3/0.05 s", "[gaits][fast]") {
  check_walk(walk(20, 0.15, 0.3, 0.05));
}

TEST_CASE("TORO walks 20 steps of 0.20 m sideways at T_SS/T_DS = 0.5/0.1 s", "[gaits][lateral]") {
  auto spec = walk(20, 0.0, 0.5, 0.1);
  spec.gait.step_lateral = 0.20;
  check_walk(spec);
}

TEST_CASE("TORO turns 30 degrees a step for 20 steps at T_SS/T_DS = 0.5/0.1 s", "[gaits][turning]") {
  auto spec = walk(20, 0.0, 0.5, 0.1);
  spec.gait.turn = std::numbers::pi / 6.0;
  check_walk(spec);
}
