#pragma once
/// @file
/// External forces on a link over a time window (pushes, swing-foot
/// disturbances: the same mechanism on a different link).

#include <string>

#include <Eigen/Core>

namespace dcmstress::sim {

/// A constant force on a link, applied at a point fixed in the link, over
/// [t_start, t_start + duration). Steps that overlap the window partly get the
/// force scaled by the overlap, so the delivered impulse is f_W * duration.
struct LinkForce {
  std::string link;                                  // URDF link name
  Eigen::Vector3d p_link = Eigen::Vector3d::Zero();  // m; point of application, link frame
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();     // N; force, world frame
  double t_start = 0.0;                              // s
  double duration = 0.0;                             // s; > 0

  /// The force that delivers `impulse_W` [Ns] over `duration` [s]
  /// (Simulator::add_link_force rejects a duration that is not positive).
  static LinkForce from_impulse(std::string link, const Eigen::Vector3d& p_link, const Eigen::Vector3d& impulse_W,
                                double t_start, double duration);
};

}  // namespace dcmstress::sim
