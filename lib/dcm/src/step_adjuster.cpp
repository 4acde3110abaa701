#include "dcmstress/dcm/step_adjuster.hpp"

#include <stdexcept>
#include <string>

#include "dcmstress/dcm/ankle_set.hpp"
#include "dcmstress/dcm/footstep_sensitivity.hpp"

namespace dcmstress::dcm {

namespace {

const StepLimits& checked(const StepLimits& limits) {
  validate(limits);
  return limits;
}

const ConvexPolygon& checked(const ConvexPolygon& virtual_foot) {
  if (virtual_foot.size() < 3 || 2 * virtual_foot.size() > kMaxPolygonVertices) {
    throw std::invalid_argument("StepAdjuster: the virtual foot must be a polygon of 3 to " +
                                std::to_string(kMaxPolygonVertices / 2) + " vertices, got " +
                                std::to_string(virtual_foot.size()));
  }
  return virtual_foot;
}

}  // namespace

StepAdjuster::StepAdjuster(const Timing& timing, const ConvexPolygon& virtual_foot, const StepLimits& limits)
    : coeffs_(timing), virtual_foot_(checked(virtual_foot)), limits_(checked(limits)) {}

/// Seed paper eqs. (11), (22) with (15)/(20) for the ankle set and (24)/(26) for f_step.
StepAdjustment StepAdjuster::solve(const FootstepPlan& planned, const Phase& phase,
                                   const Eigen::Vector2d& xi_err) const noexcept {
  StepAdjustment out;
  out.phase = phase;
  out.xi_err = xi_err;
  out.ankle_set = ankle_set(coeffs_, planned, phase, virtual_foot_);
  out.xi_ankle = out.ankle_set.closest_point(xi_err);
  out.xi_step = xi_err - out.xi_ankle;
  out.adjusted_footstep = adjustable_footstep(planned.size(), phase);
  if (!out.adjusted_footstep) {
    return out;
  }
  const std::size_t k = *out.adjusted_footstep;
  out.f_step = dcm_footstep_sensitivity(coeffs_, planned.size(), phase, k);
  out.dp = out.xi_step / out.f_step;
  out.p_W_nominal = planned[k].p_W;
  const ClampedStep step =
      clamp_to_step_limits(planned[k - 1], planned[k], out.p_W_nominal.head<2>() + out.dp, limits_);
  out.clamped = step.clamped;
  out.p_W_adjusted << step.p_W, out.p_W_nominal.z();
  return out;
}

std::optional<VrpWaypointOverride> push_adjusted_waypoint(const StepAdjustment& adjustment, double dz) noexcept {
  if (!adjustment.adjusted_footstep) {
    return std::nullopt;
  }
  return VrpWaypointOverride{*adjustment.adjusted_footstep, adjustment.p_W_adjusted + Eigen::Vector3d(0.0, 0.0, dz)};
}

}  // namespace dcmstress::dcm
