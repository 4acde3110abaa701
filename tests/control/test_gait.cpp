#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "dcmstress/control/gait.hpp"

using dcmstress::control::GaitSpec;
using dcmstress::control::plan_gait;
using dcmstress::dcm::Footstep;
using dcmstress::dcm::FootstepPlan;
using dcmstress::dcm::Side;
using dcmstress::dcm::yaw_rotation;

namespace {
const Footstep kLeft{Eigen::Vector3d(0.0, 0.1, 0.0), 0.0, Side::Left};
const Footstep kRight{Eigen::Vector3d(0.0, -0.1, 0.0), 0.0, Side::Right};

/// Lateral distance of footstep k from footstep k-1 in the frame of k-1,
/// positive toward k's own side.
double lateral_gap(const FootstepPlan& plan, std::size_t k) {
  const Eigen::Vector2d d = yaw_rotation(plan[k - 1].yaw).transpose() * (plan[k].p_W - plan[k - 1].p_W).head<2>();
  return plan[k].side == Side::Left ? d.y() : -d.y();
}
}  // namespace

TEST_CASE("forward gait: alternating sides, step length, closing step", "[gait]") {
  GaitSpec spec;
  spec.steps = 4;
  spec.step_width = 0.2;
  const FootstepPlan plan = plan_gait(spec, kLeft, kRight);
  REQUIRE(plan.size() == 2 + 5);
  CHECK(plan[0].side == Side::Left);
  CHECK(plan[1].side == Side::Right);
  for (std::size_t k = 2; k < plan.size(); ++k) {
    CHECK(plan[k].side != plan[k - 1].side);
    CHECK(lateral_gap(plan, k) == Approx(0.2));
  }
  for (std::size_t k = 2; k < plan.size() - 1; ++k) CHECK(plan[k].p_W.x() - plan[k - 1].p_W.x() == Approx(0.15));
  CHECK(plan[plan.size() - 1].p_W.x() == Approx(plan[plan.size() - 2].p_W.x()));
}

TEST_CASE("backward gait steps back", "[gait]") {
  GaitSpec spec;
  spec.steps = 3;
  spec.step_length = -0.1;
  const FootstepPlan plan = plan_gait(spec, kLeft, kRight);
  CHECK(plan[plan.size() - 1].p_W.x() == Approx(-0.3));
}

TEST_CASE("sideways gait leads with the foot on the side of motion and never crosses", "[gait]") {
  GaitSpec spec;
  spec.steps = 6;
  spec.step_length = 0.0;
  spec.step_lateral = -0.08;
  spec.step_width = 0.2;
  const FootstepPlan plan = plan_gait(spec, kLeft, kRight);
  CHECK(plan[0].side == Side::Right);
  for (std::size_t k = 2; k < plan.size(); ++k) CHECK(lateral_gap(plan, k) >= 0.2 - 1e-12);
  CHECK(plan[plan.size() - 1].p_W.y() + plan[plan.size() - 2].p_W.y() == Approx(-6 * 0.08 / 2 * 2));
}

TEST_CASE("turning 90 degrees in 9 steps ends at the turned heading", "[gait]") {
  GaitSpec spec;
  spec.steps = 9;
  spec.step_length = 0.0;
  spec.turn = std::numbers::pi / 18.0;
  const FootstepPlan plan = plan_gait(spec, kLeft, kRight);
  CHECK(plan[0].side == Side::Left);
  CHECK(plan[plan.size() - 1].yaw == Approx(std::numbers::pi / 2));
  CHECK(plan[plan.size() - 2].yaw == Approx(std::numbers::pi / 2));
  for (std::size_t k = 2; k < plan.size(); ++k) CHECK(lateral_gap(plan, k) > 0.19);
}

TEST_CASE("stepping in place lands where the feet stand", "[gait]") {
  GaitSpec spec;
  spec.steps = 2;
  spec.step_length = 0.0;
  const FootstepPlan plan = plan_gait(spec, kLeft, kRight);
  for (std::size_t k = 2; k < plan.size(); ++k)
    CHECK((plan[k].p_W - (plan[k].side == Side::Left ? kLeft.p_W : kRight.p_W)).norm() < 1e-12);
}

TEST_CASE("spare capacity and invalid specs", "[gait]") {
  GaitSpec spec;
  spec.steps = 2;
  CHECK(plan_gait(spec, kLeft, kRight, 5).capacity() == 2 + 3 + 5);
  spec.steps = 0;
  CHECK_THROWS_AS(plan_gait(spec, kLeft, kRight), std::invalid_argument);
}
