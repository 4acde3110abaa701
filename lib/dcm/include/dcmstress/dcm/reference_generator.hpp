#pragma once
/// @file
/// The DCM and VRP reference of seed paper section II-A: closed form per
/// phase, boundary values by a backward recursion over the footsteps, with the
/// start and end convention documented in phase.hpp.

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "dcmstress/dcm/footstep_plan.hpp"
#include "dcmstress/dcm/phase.hpp"
#include "dcmstress/dcm/timing.hpp"

namespace dcmstress::dcm {

/// Reference at one instant, world frame.
struct DcmReference {
  Eigen::Vector3d xi_W = Eigen::Vector3d::Zero();     ///< m, DCM
  Eigen::Vector3d xidot_W = Eigen::Vector3d::Zero();  ///< m/s, DCM velocity, (xi - v) / b
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();      ///< m, VRP
};

/// Replaces the VRP waypoint v_k = p_k + (0, 0, dz) of one footstep k, e.g. by
/// the push-adjusted footstep or the stumble-adapted waypoint (eq. (28)).
/// The midpoint waypoints w_0 and w_{n-1} are formed from the replaced value.
struct VrpWaypointOverride {
  std::size_t footstep = 0;
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  ///< m, world frame
};

/// Owns the workspace of the backward recursion, sized at construction for
/// at most max_footsteps footsteps; update() and evaluate() never allocate.
/// Call update() before any phase() or evaluate().
class ReferenceGenerator {
 public:
  /// @throws std::invalid_argument if the timing is not valid or max_footsteps < 3.
  ReferenceGenerator(const Timing& timing, std::size_t max_footsteps);

  /// Computes the waypoints and, backwards from the rest point, the boundary
  /// values xi_DS0[i] (eq. (9)) and xi_SS0[i] (eq. (5)) of every step.
  /// @throws std::length_error if plan.size() is not in [3, max_footsteps].
  void update(const FootstepPlan& plan, const std::optional<VrpWaypointOverride>& waypoint = std::nullopt);

  /// Phase at global time t of the plan given to the last update().
  Phase phase(double t) const noexcept;
  /// Reference at global time t.
  DcmReference evaluate(double t) const noexcept;
  /// Reference at a phase of the current plan: eqs. (3)-(4) in SS, (6)-(7) in DS.
  DcmReference evaluate(const Phase& phase) const noexcept;
  /// Reference at a phase with one VRP waypoint replaced (the push-adjusted
  /// footstep, the stumble-adapted waypoint), in O(1): every equation is
  /// linear in the waypoints, so it is evaluate(phase) moved by the
  /// sensitivities of footstep_sensitivity.hpp times the waypoint change.
  /// Equal (to rounding) to update(plan, waypoint) followed by evaluate(phase).
  DcmReference evaluate(const Phase& phase, const VrpWaypointOverride& waypoint) const noexcept;

  const PhaseCoefficients& coefficients() const noexcept { return coeffs_; }
  const Timing& timing() const noexcept { return coeffs_.timing(); }
  std::size_t footstep_count() const noexcept { return n_; }
  /// Global time at which the rest phase starts, s.
  double duration() const noexcept;
  /// VRP v_k = p_k + (0, 0, dz) of footstep k, or its override, k in [0, n-1].
  const Eigen::Vector3d& footstep_vrp(std::size_t k) const noexcept { return v_W_[k]; }
  /// VRP waypoint w_j, j in [0, n-1].
  const Eigen::Vector3d& waypoint(std::size_t j) const noexcept { return w_W_[j]; }
  /// DCM at the start of the single support of step i, i in [1, n-1] (n-1: rest point).
  const Eigen::Vector3d& xi_ss0(std::size_t i) const noexcept { return xi_ss0_W_[i]; }
  /// DCM at the start of the double support of step i, i in [0, n-2].
  const Eigen::Vector3d& xi_ds0(std::size_t i) const noexcept { return xi_ds0_W_[i]; }

 private:
  PhaseCoefficients coeffs_;
  std::size_t max_footsteps_;
  std::size_t n_ = 0;
  std::vector<Eigen::Vector3d> v_W_;
  std::vector<Eigen::Vector3d> w_W_;
  std::vector<Eigen::Vector3d> xi_ss0_W_;
  std::vector<Eigen::Vector3d> xi_ds0_W_;
};

}  // namespace dcmstress::dcm
