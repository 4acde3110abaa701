#include "dcmstress/dcm/phase.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dcmstress::dcm {

namespace {

/// A time this close below a phase boundary counts as the boundary itself, s,
/// so that sample times like k * dt land in the phase that starts there
/// despite rounding (xi is continuous, so the value moves by ~1e-9 m at most).
constexpr double kBoundaryTolerance = 1e-9;

}  // namespace

double walk_duration(const Timing& timing, std::size_t n_footsteps) noexcept {
  assert(n_footsteps >= 3);
  return phase_start_time(timing, n_footsteps - 2, Support::Double) + timing.t_ds;
}

double phase_start_time(const Timing& timing, std::size_t step, Support support) noexcept {
  if (step == 0) {
    return 0.0;
  }
  const double step_start = timing.t_ds + static_cast<double>(step - 1) * (timing.t_ss + timing.t_ds);
  return support == Support::Single ? step_start : step_start + timing.t_ss;
}

Phase find_phase(const Timing& timing, std::size_t n_footsteps, double t) noexcept {
  assert(n_footsteps >= 3 && std::isfinite(t));
  const double tc = t + kBoundaryTolerance;
  if (tc < timing.t_ds) {
    return Phase{0, Support::Double, t};
  }
  const std::size_t last_step = n_footsteps - 2;
  const double since_first = tc - timing.t_ds;
  const double period = timing.t_ss + timing.t_ds;
  const double whole = std::floor(since_first / period);
  std::size_t step = 1 + static_cast<std::size_t>(std::max(whole, 0.0));
  if (step > last_step) {
    step = last_step;
  }
  const double in_step = t - phase_start_time(timing, step, Support::Single);
  if (in_step + kBoundaryTolerance < timing.t_ss) {
    return Phase{step, Support::Single, std::max(in_step, 0.0)};
  }
  return Phase{step, Support::Double, std::max(in_step - timing.t_ss, 0.0)};
}

double phase_duration(const Timing& timing, Support support) noexcept {
  return support == Support::Single ? timing.t_ss : timing.t_ds;
}

double clamped_local_time(const Timing& timing, const Phase& phase) noexcept {
  return std::clamp(phase.t, 0.0, phase_duration(timing, phase.support));
}

}  // namespace dcmstress::dcm
