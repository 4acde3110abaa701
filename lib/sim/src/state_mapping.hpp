#pragma once
// The shared-convention state (base = root link frame) to and from Bullet's
// state (base = the base's principal CoM frame, docs/bullet.md pitfall 8).

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robot_description.hpp"

class btMultiBody;

namespace dcmstress::sim {

/// Sets base pose and twist and the joint coordinates; the caller then runs
/// forward kinematics and updates the colliders (docs/bullet.md, pitfall 11).
void write_state(const RobotDescription& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& v, btMultiBody& body);

/// q (7 + n) and v (6 + n) in the shared conventions.
void read_state(const RobotDescription& robot, const btMultiBody& body, Eigen::VectorXd& q, Eigen::VectorXd& v);

/// X_W_com of every segment (Bullet's link frames); needs a preceding
/// btMultiBody::forwardKinematics.
void read_com_frames(const btMultiBody& body, std::vector<Eigen::Isometry3d>& X_W_com);

/// Linear velocity of every segment's CoM in W.
void read_com_velocities(const btMultiBody& body, const std::vector<Eigen::Isometry3d>& X_W_com,
                         std::vector<Eigen::Vector3d>& v_W_com);

}  // namespace dcmstress::sim
