#include "dcmstress/dcm/footstep_sensitivity.hpp"

#include <cassert>
#include <cmath>

namespace dcmstress::dcm {

double waypoint_weight(std::size_t n, std::size_t j, std::size_t k) noexcept {
  if (j == 0) {
    return (k == 0 || k == 1) ? 0.5 : 0.0;
  }
  if (j == n - 1) {
    return (k == n - 2 || k == n - 1) ? 0.5 : 0.0;
  }
  return j == k ? 1.0 : 0.0;
}

double f_step_single_support(const PhaseCoefficients& c, double t) noexcept {
  return c.gamma_ss(t) * (1.0 - c.alpha_ds0()) * (1.0 - c.gamma_ss0() * c.gamma_ds0());
}

double f_step_double_support(const PhaseCoefficients& c, double t) noexcept {
  return c.gamma_ds(t) * c.gamma_ss0() * (1.0 - c.alpha_ds0()) * (1.0 - c.gamma_ss0() * c.gamma_ds0());
}

std::optional<std::size_t> adjustable_footstep(std::size_t n_footsteps, const Phase& phase) noexcept {
  if (phase.t < 0.0) {
    return std::nullopt;
  }
  const std::size_t k = phase.support == Support::Single ? phase.step + 1 : phase.step + 2;
  if (k >= n_footsteps) {
    return std::nullopt;
  }
  return k;
}

double vrp_footstep_sensitivity(const PhaseCoefficients& c, std::size_t n, const Phase& phase, std::size_t k) noexcept {
  assert(n >= 3 && phase.step + 2 <= n && k < n);
  const std::size_t i = phase.step;
  if (phase.support == Support::Single || phase.t < 0.0) {
    return waypoint_weight(n, i, k);
  }
  if (phase.t >= c.timing().t_ds && i + 2 == n) {
    return waypoint_weight(n, n - 1, k);
  }
  const double s = phase.t / c.timing().t_ds;
  return (1.0 - s) * waypoint_weight(n, i, k) + s * waypoint_weight(n, i + 1, k);
}

/// Seed paper eqs. (23) and (25), through the recursion of eqs. (5) and (9)
/// applied to a unit displacement of footstep k.
double dcm_footstep_sensitivity(const PhaseCoefficients& c, std::size_t n, const Phase& phase, std::size_t k) noexcept {
  assert(n >= 3 && phase.step + 2 <= n && k < n);
  const std::size_t i = phase.step;
  const double a0 = c.alpha_ds0();
  const double b0 = c.beta_ds0();
  const double g0 = c.gamma_ds0();
  const double gs0 = c.gamma_ss0();
  const auto w = [&](std::size_t j) { return waypoint_weight(n, j, k); };

  // Boundary values after footstep k do not depend on it, unless k is one of
  // the last two footsteps, which form the rest point w_{n-1}: start there.
  const bool in_rest_point = k + 2 >= n;
  const std::size_t first = in_rest_point ? n - 1 : k + 1;
  double ss_next = in_rest_point ? w(n - 1) : 0.0;  // d xi_SS0[m+1] / d p_k
  double ds = 0.0;                                  // d xi_DS0[m] / d p_k
  for (std::size_t m = first; m-- > i;) {
    ds = a0 * w(m) + b0 * w(m + 1) + g0 * ss_next;
    if (m == i) {
      break;
    }
    ss_next = (1.0 - gs0) * w(m) + gs0 * ds;
  }

  const double t = phase.t;
  if (phase.support == Support::Single) {
    const double g = c.gamma_ss(t);
    return (1.0 - g) * w(i) + g * ds;
  }
  if (t < 0.0) {
    return w(0) + std::exp(t / c.b()) * (ds - w(0));
  }
  if (t >= c.timing().t_ds && i + 2 == n) {
    return w(n - 1);
  }
  const DoubleSupportCoefficients ds_t = c.double_support(t);
  return ds_t.alpha * w(i) + ds_t.beta * w(i + 1) + ds_t.gamma * ss_next;
}

}  // namespace dcmstress::dcm
