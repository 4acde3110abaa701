#pragma once
/// @file
/// Forward kinematics, frame poses, frame velocities and frame Jacobians.
/// Nothing here allocates.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dcmstress/model/data.hpp"
#include "dcmstress/model/model.hpp"

namespace dcmstress::model {

/// Poses of all bodies (data.X_W_body) and joint axes in W (data.axis_W).
void forward_kinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// The same, plus the velocity of every body (data.v_W_body, data.w_W_body),
/// by the recursion w_i = w_p + a_i qdot_i, v_i = v_p + w_p x (p_i - p_p)
/// (the revolute joint sits at the body origin).
void forward_kinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& v);

/// X_W_frame, after forward_kinematics.
Eigen::Isometry3d frame_pose(const Model& model, const Data& data, FrameId frame);

/// [linear velocity of the frame origin in W; angular velocity in W] = J_W_frame v,
/// after forward_kinematics with v.
Vector6d frame_velocity(const Model& model, const Data& data, FrameId frame);

/// J_W_frame (6 x (6 + n)), rows [linear velocity of the frame origin in W;
/// angular velocity in W], so that [v; w] = J v. After forward_kinematics.
/// Columns: base linear [I; 0], base angular [-[p - p_base]x; I], joint j on
/// the path to the root [a_j x (p - o_j); a_j], every other joint 0.
void frame_jacobian(const Model& model, const Data& data, FrameId frame, Eigen::Ref<Eigen::MatrixXd> J_W_frame);

}  // namespace dcmstress::model
