#pragma once
/// @file
/// The set of DCM errors the ankle strategy alone can correct (seed paper
/// section IV-B), in the world xy-plane, relative to the planned DCM.

#include <cstddef>

#include "dcmstress/dcm/convex_polygon.hpp"
#include "dcmstress/dcm/footstep_plan.hpp"
#include "dcmstress/dcm/phase.hpp"
#include "dcmstress/dcm/timing.hpp"

namespace dcmstress::dcm {

/// Seed paper eq. (15): s_SS(t) = 1 - gamma_SS(t) + gamma_SS(t) alpha_DS0.
double ankle_scale_single_support(const PhaseCoefficients& c, double t) noexcept;

/// Seed paper eq. (20): s_DS(t) = 1 - alpha_DS(t) - gamma_DS(t) gamma_SS0 (1 - alpha_DS0),
/// the factor of the next foot's set.
double ankle_scale_double_support(const PhaseCoefficients& c, double t) noexcept;

/// Yaw of the foot set of VRP waypoint j: the footstep's yaw, and the mean
/// yaw of both feet at the midpoint waypoints w_0 and w_{n-1} (phase.hpp).
double waypoint_yaw(const FootstepPlan& plan, std::size_t j) noexcept;

/// XI~_ankle(t), the DCM errors (world xy) the ankle can correct in the phase:
///   SS of step i: s_SS(t) R_i V~                                    (eq. (15))
///   DS of step i: alpha_DS(t) R_i V~ (+) s_DS(t) R_{i+1} V~          (eq. (20))
///   final DS:     alpha_DS(t) R_{n-2} V~ (+) (1 - alpha_DS(t)) R_{n-1} V~
///                 (the same derivation with the rest point as the next
///                 step; it equals V~ at the rest point, continuous into rest).
/// virtual_foot is V~ in the foot frame (VRP adjustments about the foot
/// centre); local times outside the phase are clamped into it.
/// Requires 2 * virtual_foot.size() <= kMaxPolygonVertices.
ConvexPolygon ankle_set(const PhaseCoefficients& c, const FootstepPlan& plan, const Phase& phase,
                        const ConvexPolygon& virtual_foot) noexcept;

}  // namespace dcmstress::dcm
