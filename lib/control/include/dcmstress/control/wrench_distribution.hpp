#pragma once
/// @file
/// Distribution of the desired total contact wrench over the stance feet.
///
/// The DCM law asks for a total force F on the CoM and the torso task for a
/// moment M about the CoM. On flat ground the pair fixes the point c where the
/// resultant must cross the ground (the centre of pressure of the whole robot):
///   c_xy = x_xy + (d_z F_xy + (-M_y, M_x)) / F_z,   d_z = h - x_z,
/// h the ground height. Priorities, in order:
///  1. the force line through the CoM (the CMP, M = 0) inside the support
///     region; if it falls outside, it is moved to the closest support point
///     and the horizontal force is reduced to match (this saturation is the
///     limit of the ankle strategy);
///  2. the torso moment, by moving c within the support region;
///  3. friction: |F_xy| <= mu F_z.
/// Single support: the whole wrench on the stance foot at c. Double support:
/// the weight share of each foot follows where c lies between the foot centres
/// (projected on the segment joining them), capped by each foot's share limit
/// (the caller ramps a foot in and out around touchdown and lift-off); each
/// foot's centre of pressure is the common offset of c from the weighted
/// centre, clamped into that foot's polygon.

#include <array>

#include <Eigen/Core>

#include "dcmstress/dcm/convex_polygon.hpp"

namespace dcmstress::control {

struct WrenchDistributionConfig {
  double friction = 0.6;          ///< 1, friction coefficient used for the cone (below the
                                  ///< true one, as a margin)
  double min_normal_force = 1.0;  ///< N, total normal force below which nothing is commanded
  double torsion_radius = 0.03;   ///< m, yaw torque of a foot limited to friction * f_z * this
};

/// A foot that may carry load: its sole frame on the ground and its polygon.
struct SupportFoot {
  Eigen::Vector3d p_W_sole = Eigen::Vector3d::Zero();  ///< m, sole frame origin
  double yaw = 0.0;                                    ///< rad, sole heading
  const dcm::ConvexPolygon* polygon = nullptr;         ///< real foot, sole frame xy
  double share_limit = 0.0;                            ///< 1, largest share of the load, 0 (swing) .. 1 (stance)
};

/// The wrench the ground is to apply to one foot.
struct FootWrench {
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();         ///< N, force
  Eigen::Vector3d tau_W_sole = Eigen::Vector3d::Zero();  ///< N m, torque about the sole origin
  Eigen::Vector2d cop_W = Eigen::Vector2d::Zero();       ///< m, centre of pressure
  double share = 0.0;                                    ///< 1, fraction of the total load
};

/// The distributed wrench and what saturated on the way.
struct WrenchDistribution {
  std::array<FootWrench, 2> feet;
  Eigen::Vector3d f_W_total = Eigen::Vector3d::Zero();  ///< N, after saturation
  Eigen::Vector2d cop_W = Eigen::Vector2d::Zero();      ///< m, of the whole robot
  bool cmp_saturated = false;                           ///< the force line was moved
};

/// Distributes F_W (total force on the robot) and M_W_com (moment about the
/// CoM) over the feet whose share_limit > 0. Allocation-free.
/// Requires at least one foot with share_limit > 0 and a polygon. The support
/// region is the convex hull of the loaded feet's polygons.
WrenchDistribution distribute_wrench(const WrenchDistributionConfig& config, const Eigen::Vector3d& F_W,
                                     const Eigen::Vector3d& M_W_com, const Eigen::Vector3d& p_W_com,
                                     const std::array<SupportFoot, 2>& feet);

}  // namespace dcmstress::control
