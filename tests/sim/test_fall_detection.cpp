#include <catch2/catch.hpp>

#include "fall_detection.hpp"

using namespace dcmstress::sim;

namespace {

FallCheckInput standing_input() {
  FallCheckInput in;
  in.t = 1.5;
  in.pelvis_height = 1.0;
  in.p_W_com_xy = Eigen::Vector2d(0.0, 0.0);
  in.support_points = {{-0.1, -0.15}, {0.1, -0.15}, {0.1, 0.15}, {-0.1, 0.15}};
  return in;
}

}  // namespace

TEST_CASE("no fall while standing over the support", "[sim][fall]") {
  CHECK_FALSE(check_fall(FallConfig{}, standing_input()));
}

TEST_CASE("a non-foot link on the ground is a fall, naming the link", "[sim][fall]") {
  FallCheckInput in = standing_input();
  in.touching_link = "l_hand";
  const auto fall = check_fall(FallConfig{}, in);
  REQUIRE(fall);
  CHECK(fall->reason == FallReason::kNonFootContact);
  CHECK(fall->link == "l_hand");
  CHECK(fall->t == 1.5);
  CHECK(to_string(fall->reason) == "non_foot_contact");
}

TEST_CASE("the pelvis below its height is a fall", "[sim][fall]") {
  FallCheckInput in = standing_input();
  in.pelvis_height = 0.59;
  const auto fall = check_fall(FallConfig{}, in);
  REQUIRE(fall);
  CHECK(fall->reason == FallReason::kPelvisLow);
}

TEST_CASE("the CoM beyond the support distance is a fall, not within it", "[sim][fall]") {
  FallConfig config;
  config.com_max_distance_to_support = 0.05;
  FallCheckInput in = standing_input();
  in.p_W_com_xy = Eigen::Vector2d(0.14, 0.0);
  CHECK_FALSE(check_fall(config, in));
  in.p_W_com_xy = Eigen::Vector2d(0.16, 0.0);
  const auto fall = check_fall(config, in);
  REQUIRE(fall);
  CHECK(fall->reason == FallReason::kComOutsideSupport);
}

TEST_CASE("no support rule while no foot is in contact", "[sim][fall]") {
  FallCheckInput in = standing_input();
  in.support_points.clear();
  in.p_W_com_xy = Eigen::Vector2d(5.0, 0.0);
  CHECK_FALSE(check_fall(FallConfig{}, in));
}
