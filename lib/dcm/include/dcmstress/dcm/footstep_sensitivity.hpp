#pragma once
/// @file
/// How the DCM reference moves with a footstep: f_step of the stepping
/// strategy (seed paper section IV-C) and the footstep it adjusts.

#include <cstddef>
#include <optional>

#include "dcmstress/dcm/phase.hpp"
#include "dcmstress/dcm/timing.hpp"

namespace dcmstress::dcm {

/// Seed paper eq. (24): f_step(t) = gamma_SS(t) (1 - alpha_DS0)(1 - gamma_SS0 gamma_DS0),
/// single support of a step inside the walk (the next step is not the last).
double f_step_single_support(const PhaseCoefficients& c, double t) noexcept;

/// Seed paper eq. (26): f_step(t) = gamma_DS(t) gamma_SS0 (1 - alpha_DS0)(1 - gamma_SS0 gamma_DS0),
/// double support of a step inside the walk.
double f_step_double_support(const PhaseCoefficients& c, double t) noexcept;

/// The footstep the stepping strategy adjusts (section IV-C): p_{i+1} in the
/// single support of step i, p_{i+2} in its double support; none before the
/// walk (t < 0), in the final double support and the rest after it.
std::optional<std::size_t> adjustable_footstep(std::size_t n_footsteps, const Phase& phase) noexcept;

/// Weight of footstep k in VRP waypoint j of an n-footstep plan: 1 for
/// j = k inside the walk, 1/2 for the footsteps of the midpoints w_0 and
/// w_{n-1} (phase.hpp), 0 otherwise.
double waypoint_weight(std::size_t n_footsteps, std::size_t j, std::size_t k) noexcept;

/// d v_ref / d p_k at the phase (eqs. (3), (6)), a scalar like the one below.
double vrp_footstep_sensitivity(const PhaseCoefficients& c, std::size_t n_footsteps, const Phase& phase,
                                std::size_t k) noexcept;

/// d xi_ref / d p_k at the phase, a scalar s with d xi_ref = s I d p_k
/// (eqs. (23), (25)), exact for the start and end convention of phase.hpp:
/// it equals eq. (24) or (26) inside the walk and accounts for the midpoint
/// waypoints near its ends. O(k - i) scalar operations (O(n) for the last two
/// footsteps), no allocation.
double dcm_footstep_sensitivity(const PhaseCoefficients& c, std::size_t n_footsteps, const Phase& phase,
                                std::size_t k) noexcept;

}  // namespace dcmstress::dcm
