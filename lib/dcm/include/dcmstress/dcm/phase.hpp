#pragma once
/// @file
/// The time line of a walk over n >= 3 footsteps (index convention in
/// footstep_plan.hpp) and the lookup of the phase at a global time t.
///
/// A *step* i is a single support (SS) on footstep i, while the other foot
/// swings to footstep i+1, followed by a double support (DS) moving the VRP
/// from waypoint i to waypoint i+1. VRP waypoints w_j (seed paper eq. (2)):
///   w_0     = midpoint of v_0 and v_1            (both feet, before the walk)
///   w_j     = v_j = p_j + (0, 0, dz), 1 <= j <= n-2
///   w_{n-1} = midpoint of v_{n-2} and v_{n-1}    (both feet, after the walk)
/// Time line, with global time t in seconds:
///   t < 0                     before the walk: VRP at w_0, the DCM leaves the rest
///                             point w_0 exponentially (exact solution of eq. (1)),
///                             reported as step 0, DS, local time t < 0;
///   [0, T_DS)                 step 0: initial DS from w_0 to the first stance foot w_1;
///   steps i = 1 .. n-2, each starting at T_DS + (i-1)(T_SS + T_DS):
///                             SS on footstep i for T_SS, then DS from w_i to w_{i+1};
///   t >= T_DS + (n-2)(T_SS + T_DS)  rest: the DCM stands at w_{n-1}, reported as
///                             the final DS (step n-2) with local time t >= T_DS.
/// A phase boundary belongs to the phase that starts there (times up to 1e-9 s
/// below a boundary count as the boundary, against rounding of sample times).

#include <cstddef>

#include "dcmstress/dcm/timing.hpp"

namespace dcmstress::dcm {

enum class Support { Single, Double };

struct Phase {
  std::size_t step = 0;  ///< step index i, 0 .. n-2
  Support support = Support::Double;
  double t = 0.0;  ///< s, local time since the phase started
};

/// Start of the rest phase: T_DS + (n - 2)(T_SS + T_DS), s (n >= 3 footsteps).
double walk_duration(const Timing& timing, std::size_t n_footsteps) noexcept;

/// Global time at which the given phase of a step starts, s.
double phase_start_time(const Timing& timing, std::size_t step, Support support) noexcept;

/// The phase at global time t for a plan of n >= 3 footsteps. O(1).
Phase find_phase(const Timing& timing, std::size_t n_footsteps, double t) noexcept;

/// Duration of a phase of the given support, s.
double phase_duration(const Timing& timing, Support support) noexcept;

/// Local time clamped to the phase's own interval [0, duration].
double clamped_local_time(const Timing& timing, const Phase& phase) noexcept;

}  // namespace dcmstress::dcm
