#include "dcmstress/dcm/reference_generator.hpp"

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dcmstress/dcm/footstep_sensitivity.hpp"

namespace dcmstress::dcm {

namespace {

std::size_t checked_capacity(std::size_t max_footsteps) {
  if (max_footsteps < 3) {
    throw std::invalid_argument("ReferenceGenerator: max_footsteps must be >= 3, got " + std::to_string(max_footsteps));
  }
  return max_footsteps;
}

}  // namespace

ReferenceGenerator::ReferenceGenerator(const Timing& timing, std::size_t max_footsteps)
    : coeffs_(timing),
      max_footsteps_(checked_capacity(max_footsteps)),
      v_W_(max_footsteps, Eigen::Vector3d::Zero()),
      w_W_(max_footsteps, Eigen::Vector3d::Zero()),
      xi_ss0_W_(max_footsteps, Eigen::Vector3d::Zero()),
      xi_ds0_W_(max_footsteps, Eigen::Vector3d::Zero()) {}

/// Seed paper eq. (2) for the waypoints, eqs. (5) and (9) for the recursion.
void ReferenceGenerator::update(const FootstepPlan& plan, const std::optional<VrpWaypointOverride>& waypoint) {
  const std::size_t n = plan.size();
  if (n < 3 || n > max_footsteps_) {
    throw std::length_error("ReferenceGenerator::update: the plan has " + std::to_string(n) +
                            " footsteps; allowed 3 to " + std::to_string(max_footsteps_));
  }
  assert(!waypoint || waypoint->footstep < n);
  n_ = n;
  const Eigen::Vector3d dz_W(0.0, 0.0, timing().dz);
  for (std::size_t k = 0; k < n; ++k) {
    v_W_[k] = plan[k].p_W + dz_W;
  }
  if (waypoint) {
    v_W_[waypoint->footstep] = waypoint->v_W;
  }
  w_W_[0] = 0.5 * (v_W_[0] + v_W_[1]);
  for (std::size_t j = 1; j + 1 < n; ++j) {
    w_W_[j] = v_W_[j];
  }
  w_W_[n - 1] = 0.5 * (v_W_[n - 2] + v_W_[n - 1]);

  const double a0 = coeffs_.alpha_ds0();
  const double b0 = coeffs_.beta_ds0();
  const double g0 = coeffs_.gamma_ds0();
  const double gs0 = coeffs_.gamma_ss0();
  xi_ss0_W_[n - 1] = w_W_[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) {
    xi_ds0_W_[i] = a0 * w_W_[i] + b0 * w_W_[i + 1] + g0 * xi_ss0_W_[i + 1];
    if (i >= 1) {
      xi_ss0_W_[i] = (1.0 - gs0) * w_W_[i] + gs0 * xi_ds0_W_[i];
    }
  }
}

double ReferenceGenerator::duration() const noexcept { return walk_duration(timing(), n_); }

Phase ReferenceGenerator::phase(double t) const noexcept { return find_phase(timing(), n_, t); }

DcmReference ReferenceGenerator::evaluate(double t) const noexcept { return evaluate(phase(t)); }

DcmReference ReferenceGenerator::evaluate(const Phase& phase) const noexcept {
  assert(n_ >= 3 && phase.step + 2 <= n_);
  const std::size_t i = phase.step;
  const double t = phase.t;
  DcmReference ref;
  if (phase.support == Support::Single) {
    const double g = coeffs_.gamma_ss(t);
    ref.v_W = w_W_[i];
    ref.xi_W = (1.0 - g) * w_W_[i] + g * xi_ds0_W_[i];
  } else if (t < 0.0) {
    ref.v_W = w_W_[0];
    ref.xi_W = w_W_[0] + std::exp(t / coeffs_.b()) * (xi_ds0_W_[0] - w_W_[0]);
  } else if (t >= timing().t_ds && i + 2 == n_) {
    ref.v_W = w_W_[n_ - 1];
    ref.xi_W = w_W_[n_ - 1];
  } else {
    const double s = t / timing().t_ds;
    ref.v_W = (1.0 - s) * w_W_[i] + s * w_W_[i + 1];
    const DoubleSupportCoefficients ds = coeffs_.double_support(t);
    ref.xi_W = ds.alpha * w_W_[i] + ds.beta * w_W_[i + 1] + ds.gamma * xi_ss0_W_[i + 1];
  }
  ref.xidot_W = (ref.xi_W - ref.v_W) / coeffs_.b();
  return ref;
}

DcmReference ReferenceGenerator::evaluate(const Phase& phase, const VrpWaypointOverride& waypoint) const noexcept {
  assert(waypoint.footstep < n_);
  const std::size_t k = waypoint.footstep;
  const Eigen::Vector3d delta_W = waypoint.v_W - v_W_[k];
  DcmReference ref = evaluate(phase);
  ref.xi_W += dcm_footstep_sensitivity(coeffs_, n_, phase, k) * delta_W;
  ref.v_W += vrp_footstep_sensitivity(coeffs_, n_, phase, k) * delta_W;
  ref.xidot_W = (ref.xi_W - ref.v_W) / coeffs_.b();
  return ref;
}

}  // namespace dcmstress::dcm
