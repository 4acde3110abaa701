#pragma once
/// @file
/// The stepping strategy of seed paper section IV: split the DCM error into
/// the part the ankle corrects and the rest, and move the adjustable footstep
/// so that the rest is corrected too, within the kinematic step limits.

#include <cstddef>
#include <optional>

#include <Eigen/Core>

#include "dcmstress/dcm/convex_polygon.hpp"
#include "dcmstress/dcm/footstep_plan.hpp"
#include "dcmstress/dcm/phase.hpp"
#include "dcmstress/dcm/reference_generator.hpp"
#include "dcmstress/dcm/step_limits.hpp"
#include "dcmstress/dcm/timing.hpp"

namespace dcmstress::dcm {

/// The result of one solve; every vector is world xy unless noted.
struct StepAdjustment {
  Phase phase;
  ConvexPolygon ankle_set;                                 ///< XI~_ankle(t), DCM errors, m
  Eigen::Vector2d xi_err = Eigen::Vector2d::Zero();        ///< m, xi_measured - xi_plan
  Eigen::Vector2d xi_ankle = Eigen::Vector2d::Zero();      ///< m, closest point of the ankle set
  Eigen::Vector2d xi_step = Eigen::Vector2d::Zero();       ///< m, xi_err - xi_ankle (eq. (11))
  std::optional<std::size_t> adjusted_footstep;            ///< none in the final DS and the rest
  double f_step = 0.0;                                     ///< d xi / d p of the adjusted footstep, (0, 1)
  Eigen::Vector2d dp = Eigen::Vector2d::Zero();            ///< m, xi_step / f_step (eq. (22)), before clamping
  Eigen::Vector3d p_W_nominal = Eigen::Vector3d::Zero();   ///< m, planned adjusted footstep
  Eigen::Vector3d p_W_adjusted = Eigen::Vector3d::Zero();  ///< m, p_nominal + dp after clamping (z kept)
  bool clamped = false;                                    ///< true if a step limit was active
};

/// Stateless solver of the stepping strategy; solve() is allocation-free.
class StepAdjuster {
 public:
  /// virtual_foot: V~ of the paper, in the foot frame (e.g. a 0.10 m x 0.06 m
  /// rectangle), at most kMaxPolygonVertices / 2 vertices.
  /// @throws std::invalid_argument on invalid timing, limits or foot polygon.
  StepAdjuster(const Timing& timing, const ConvexPolygon& virtual_foot, const StepLimits& limits = {});

  /// One push recovery solve on the PLANNED footsteps at a phase of them:
  /// ankle set, projection of xi_err, f_step, dp and the clamped footstep.
  /// f_step is dcm_footstep_sensitivity(), so the reference recomputed from
  /// the adjusted footstep is xi_plan + f_step * (p_adjusted - p_nominal).
  StepAdjustment solve(const FootstepPlan& planned, const Phase& phase, const Eigen::Vector2d& xi_err) const noexcept;

  const PhaseCoefficients& coefficients() const noexcept { return coeffs_; }
  const ConvexPolygon& virtual_foot() const noexcept { return virtual_foot_; }
  const StepLimits& limits() const noexcept { return limits_; }

 private:
  PhaseCoefficients coeffs_;
  ConvexPolygon virtual_foot_;
  StepLimits limits_;
};

/// The VRP waypoint of the adjusted footstep, v = p_adjusted + (0, 0, dz)
/// (eq. (2)), for ReferenceGenerator::update(); none if nothing is adjustable.
std::optional<VrpWaypointOverride> push_adjusted_waypoint(const StepAdjustment& adjustment, double dz) noexcept;

}  // namespace dcmstress::dcm
