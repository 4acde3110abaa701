#pragma once
/// @file
/// The once-per-tick model update of the controller.

#include <Eigen/Core>

#include "dcmstress/model/data.hpp"
#include "dcmstress/model/model.hpp"

namespace dcmstress::model {

/// forward_kinematics(q, v), center_of_mass and generalized_gravity: after it,
/// frame_pose, frame_velocity, frame_jacobian, com_velocity, com_jacobian and
/// centroidal_momentum may be called. Allocates nothing.
void update(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
            const Eigen::Ref<const Eigen::VectorXd>& v);

}  // namespace dcmstress::model
