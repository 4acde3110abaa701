#pragma once
/// @file
/// Helpers for the configuration vector q = [p_W_base, quat(x, y, z, w), joints].

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dcmstress/model/model.hpp"

namespace dcmstress::model {

/// Base at the origin, identity orientation, every joint at zero.
Eigen::VectorXd neutral_configuration(const Model& model);

/// X_W_base from q (the quaternion is normalized).
Eigen::Isometry3d base_pose(const Eigen::Ref<const Eigen::VectorXd>& q);

/// Writes X_W_base into the first 7 entries of q.
void set_base_pose(const Eigen::Isometry3d& X_W_base, Eigen::Ref<Eigen::VectorXd> q);

/// q_out = q (+) v dt: the base moves with its world-frame twist held
/// constant over dt (p += v dt, R = exp([w dt]x) R), joints q += qdot dt.
/// q_out may alias q.
void integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, double dt, Eigen::Ref<Eigen::VectorXd> q_out);

}  // namespace dcmstress::model
