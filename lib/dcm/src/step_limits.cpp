#include "dcmstress/dcm/step_limits.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dcmstress::dcm {

namespace {

void require_non_negative(double value, const char* name) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(std::string("StepLimits::") + name + " must be finite and >= 0, got " +
                                std::to_string(value));
  }
}

}  // namespace

void validate(const StepLimits& limits) {
  require_non_negative(limits.max_dx, "max_dx");
  require_non_negative(limits.max_dy, "max_dy");
  require_non_negative(limits.min_foot_distance, "min_foot_distance");
}

ClampedStep clamp_to_step_limits(const Footstep& stance, const Footstep& nominal, const Eigen::Vector2d& p_W_step,
                                 const StepLimits& limits) noexcept {
  const Eigen::Matrix2d R_W_stance = yaw_rotation(stance.yaw);
  const Eigen::Vector2d p_W_stance = stance.p_W.head<2>();
  const Eigen::Vector2d d = R_W_stance.transpose() * (p_W_step - p_W_stance);
  const Eigen::Vector2d d_nominal = R_W_stance.transpose() * (nominal.p_W.head<2>() - p_W_stance);

  Eigen::Vector2d d_clamped;
  d_clamped.x() = std::clamp(d.x(), d_nominal.x() - limits.max_dx, d_nominal.x() + limits.max_dx);
  const double side = nominal.side == Side::Left ? 1.0 : -1.0;
  const double lateral_lo = std::max(side * d_nominal.y() - limits.max_dy, limits.min_foot_distance);
  const double lateral_hi = std::max(side * d_nominal.y() + limits.max_dy, limits.min_foot_distance);
  d_clamped.y() = side * std::clamp(side * d.y(), lateral_lo, lateral_hi);

  ClampedStep out;
  out.clamped = d_clamped != d;
  out.p_W = out.clamped ? Eigen::Vector2d(p_W_stance + R_W_stance * d_clamped) : p_W_step;
  return out;
}

}  // namespace dcmstress::dcm
