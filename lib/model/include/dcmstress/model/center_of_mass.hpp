#pragma once
/// @file
/// Centre of mass, its velocity and its Jacobian. Nothing here allocates.

#include <Eigen/Core>

#include "dcmstress/model/data.hpp"
#include "dcmstress/model/model.hpp"

namespace dcmstress::model {

/// data.p_W_com and the subtree mass moments data.mc_W_subtree, after
/// forward_kinematics.
void center_of_mass(const Model& model, Data& data);

/// m/s, the CoM velocity in W, sum m_b v_com_b / m, after forward_kinematics
/// with v.
Eigen::Vector3d com_velocity(const Model& model, const Data& data);

/// J_W_com (3 x (6 + n)), p_W_com dot = J v, after center_of_mass. Columns:
/// base linear I, base angular -[p_com - p_base]x, joint j
/// a_j x (c_j - o_j) m_j / m with m_j, c_j the mass and CoM of the subtree it moves.
void com_jacobian(const Model& model, const Data& data, Eigen::Ref<Eigen::MatrixXd> J_W_com);

}  // namespace dcmstress::model
