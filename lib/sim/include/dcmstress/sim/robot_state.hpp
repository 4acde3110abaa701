#pragma once
/// @file
/// What the simulator senses for the controller after a step.

#include <vector>

#include <Eigen/Core>

namespace dcmstress::sim {

/// Ground contact of one foot, averaged over the last step.
struct FootContact {
  bool in_contact = false;  // a positive normal force at some contact point
  int num_points = 0;       // contact points with a positive normal force in the step's last substep
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();         // N; total force of the ground on the foot
  Eigen::Vector3d tau_W_foot = Eigen::Vector3d::Zero();  // Nm; its torque about the foot link origin, in W
  Eigen::Vector3d p_W_cop = Eigen::Vector3d::Zero();     // m; centre of pressure (normal forces); zero
                                                         // when not in contact
};

/// State in the shared conventions (q: 7 + n, v: 6 + n; the base is the root
/// link frame, not its centre of mass).
struct RobotState {
  double t = 0.0;                 // s
  Eigen::VectorXd q;              // [p_W_base, quaternion (x, y, z, w) of R_W_base, joint positions]
  Eigen::VectorXd v;              // [v_W_base, w_W_base, joint velocities]
  std::vector<FootContact> feet;  // in the order of SimConfig::foot_links
};

}  // namespace dcmstress::sim
