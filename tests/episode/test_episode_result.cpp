// Episode outcomes: their names read back, unknown names are refused; a
// touchdown's position error is in the ground plane only and its yaw error
// wraps at +-pi.

#include <catch2/catch.hpp>

#include <numbers>

#include "dcmstress/episode/episode_result.hpp"

using namespace dcmstress::episode;
using std::numbers::pi;

TEST_CASE("outcome names read back; other text is no outcome", "[episode_result]") {
  CHECK(to_string(Outcome::Recovered) == "recovered");
  CHECK(to_string(Outcome::Fell) == "fell");
  CHECK(to_string(Outcome::Error) == "error");
  for (const Outcome outcome : {Outcome::Recovered, Outcome::Fell, Outcome::Error})
    CHECK(outcome_from_string(to_string(outcome)) == outcome);
  CHECK_FALSE(outcome_from_string("Recovered"));
  CHECK_FALSE(outcome_from_string("fell "));
  CHECK_FALSE(outcome_from_string("fallen"));
  CHECK_FALSE(outcome_from_string(""));
}

TEST_CASE("a touchdown's error is its distance in the ground plane", "[episode_result]") {
  TouchdownRecord t;
  CHECK(t.error() == 0.0);
  t.p_W_target = Eigen::Vector3d(1.0, 0.2, 0.0);
  t.p_W_landed = Eigen::Vector3d(1.03, 0.16, 0.05);  // 0.03, -0.04 in xy; z does not count
  CHECK(t.error() == Approx(0.05));
  t.p_W_landed = Eigen::Vector3d(1.0, 0.2, -0.3);
  CHECK(t.error() == 0.0);
}

TEST_CASE("a touchdown's yaw error is the smallest angle between the yaws", "[episode_result]") {
  TouchdownRecord t;
  t.yaw_target = 0.1;
  t.yaw_landed = 0.3;
  CHECK(t.yaw_error() == Approx(0.2));
  t.yaw_landed = -0.1;
  CHECK(t.yaw_error() == Approx(0.2));
  // Across +-pi: 3.1 and -3.1 rad are 2 pi - 6.2 apart, not 6.2.
  t.yaw_target = 3.1;
  t.yaw_landed = -3.1;
  CHECK(t.yaw_error() == Approx(2 * pi - 6.2));
  t.yaw_target = -pi + 0.01;
  t.yaw_landed = pi - 0.01;
  CHECK(t.yaw_error() == Approx(0.02));
  // A whole turn is no error.
  t.yaw_target = 0.5;
  t.yaw_landed = 0.5 + 2 * pi;
  CHECK(t.yaw_error() == Approx(0.0).margin(1e-12));
  t.yaw_landed = 0.5 + pi;
  CHECK(t.yaw_error() == Approx(pi));
}
