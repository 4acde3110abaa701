#include "dcmstress/dcm/ankle_set.hpp"

#include <cassert>
#include <cmath>

namespace dcmstress::dcm {

double ankle_scale_single_support(const PhaseCoefficients& c, double t) noexcept {
  const double g = c.gamma_ss(t);
  return 1.0 - g + g * c.alpha_ds0();
}

namespace {

double ankle_scale_double_support(const PhaseCoefficients& c, const DoubleSupportCoefficients& ds) noexcept {
  return 1.0 - ds.alpha - ds.gamma * c.gamma_ss0() * (1.0 - c.alpha_ds0());
}

}  // namespace

double ankle_scale_double_support(const PhaseCoefficients& c, double t) noexcept {
  return ankle_scale_double_support(c, c.double_support(t));
}

double waypoint_yaw(const FootstepPlan& plan, std::size_t j) noexcept {
  const std::size_t n = plan.size();
  assert(j < n);
  if (j != 0 && j != n - 1) {
    return plan[j].yaw;
  }
  const double a = plan[j == 0 ? 0 : n - 2].yaw;
  const double b = plan[j == 0 ? 1 : n - 1].yaw;
  return std::atan2(std::sin(a) + std::sin(b), std::cos(a) + std::cos(b));
}

ConvexPolygon ankle_set(const PhaseCoefficients& c, const FootstepPlan& plan, const Phase& phase,
                        const ConvexPolygon& virtual_foot) noexcept {
  assert(2 * virtual_foot.size() <= kMaxPolygonVertices);
  const std::size_t i = phase.step;
  const double t = clamped_local_time(c.timing(), phase);
  if (phase.support == Support::Single) {
    return virtual_foot.rotated(waypoint_yaw(plan, i)).scaled(ankle_scale_single_support(c, t));
  }
  const DoubleSupportCoefficients ds = c.double_support(t);
  const bool final_ds = i + 2 == plan.size();
  const double next_scale = final_ds ? 1.0 - ds.alpha : ankle_scale_double_support(c, ds);
  return minkowski_sum(virtual_foot.rotated(waypoint_yaw(plan, i)).scaled(ds.alpha),
                       virtual_foot.rotated(waypoint_yaw(plan, i + 1)).scaled(next_scale));
}

}  // namespace dcmstress::dcm
