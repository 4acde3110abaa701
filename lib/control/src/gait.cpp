#include "dcmstress/control/gait.hpp"

#include <cmath>
#include <stdexcept>

namespace dcmstress::control {
namespace {

struct Pose2 {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double yaw = 0.0;

  /// This pose moved by (dx, dy) in its own frame, then turned by dyaw.
  Pose2 advanced(double dx, double dy, double dyaw) const {
    return {p + dcm::yaw_rotation(yaw) * Eigen::Vector2d(dx, dy), yaw + dyaw};
  }
};

dcm::Footstep foot_at(const Pose2& mid, dcm::Side side, double width, double z) {
  const double sign = side == dcm::Side::Left ? 1.0 : -1.0;
  const Pose2 foot = mid.advanced(0.0, sign * 0.5 * width, 0.0);
  return {Eigen::Vector3d(foot.p.x(), foot.p.y(), z), foot.yaw, side};
}

dcm::Side other(dcm::Side s) { return s == dcm::Side::Left ? dcm::Side::Right : dcm::Side::Left; }

}  // namespace

dcm::Side first_swing_side(const GaitSpec& spec) noexcept {
  if (spec.step_lateral != 0.0) return spec.step_lateral > 0.0 ? dcm::Side::Left : dcm::Side::Right;
  if (spec.turn != 0.0) return spec.turn > 0.0 ? dcm::Side::Left : dcm::Side::Right;
  return dcm::Side::Left;
}

dcm::FootstepPlan plan_gait(const GaitSpec& spec, const dcm::Footstep& left_foot, const dcm::Footstep& right_foot,
                            std::size_t spare_capacity) {
  if (spec.steps < 1 || !(spec.step_width > 0.0))
    throw std::invalid_argument("plan_gait: steps must be >= 1 and step_width > 0");
  const std::size_t landings = static_cast<std::size_t>(spec.steps) + 1;
  dcm::FootstepPlan plan(2 + landings + spare_capacity);

  const dcm::Side first = first_swing_side(spec);
  const dcm::Side leading = first;
  plan.push_back(first == dcm::Side::Left ? left_foot : right_foot);
  plan.push_back(first == dcm::Side::Left ? right_foot : left_foot);

  // Mean heading of both feet (angles averaged on the circle).
  const double yaw0 = std::atan2(std::sin(left_foot.yaw) + std::sin(right_foot.yaw),
                                 std::cos(left_foot.yaw) + std::cos(right_foot.yaw));
  Pose2 mid{0.5 * (left_foot.p_W + right_foot.p_W).head<2>(), yaw0};
  const double z = 0.5 * (left_foot.p_W.z() + right_foot.p_W.z());

  dcm::Side swing = first;
  for (int k = 0; k < spec.steps; ++k, swing = other(swing)) {
    const double lateral = swing == leading ? spec.step_lateral : 0.0;
    mid = mid.advanced(spec.step_length, lateral, spec.turn);
    plan.push_back(foot_at(mid, swing, spec.step_width, z));
  }
  plan.push_back(foot_at(mid, swing, spec.step_width, z));
  return plan;
}

}  // namespace dcmstress::control
