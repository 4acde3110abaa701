#pragma once
/// @file
/// The mutable workspace of the model algorithms: one per episode (or per
/// thread). Sized once from a Model; the algorithms only write into it, so a
/// control tick allocates nothing.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dcmstress/model/model.hpp"

namespace dcmstress::model {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

struct Data {
  explicit Data(const Model& model);

  // forward_kinematics(model, data, q)
  std::vector<Eigen::Isometry3d> X_W_body;  ///< pose of each body frame in W
  std::vector<Eigen::Vector3d> axis_W;      ///< joint axis of each body in W (base: unused)

  // forward_kinematics(model, data, q, v)
  std::vector<Eigen::Vector3d> v_W_body;  ///< m/s, velocity of each body origin, in W
  std::vector<Eigen::Vector3d> w_W_body;  ///< rad/s, angular velocity of each body, in W

  // center_of_mass(model, data)
  std::vector<Eigen::Vector3d> mc_W_subtree;          ///< kg m, first mass moment of each subtree about the W origin
  Eigen::Vector3d p_W_com = Eigen::Vector3d::Zero();  ///< m, centre of mass in W

  // generalized_gravity(model, data)
  Eigen::VectorXd g;  ///< generalized gravity forces dU/dq in the layout of v (size 6 + n)

  // inverse_dynamics(model, data, vdot) and nonlinear_effects(model, data)
  std::vector<Vector6d>
      A_W_body;  ///< spatial acceleration [a_O; wdot] of each body about the W origin, without gravity
  std::vector<Vector6d>
      F_W_body;         ///< spatial force [f; n_O] the parent transmits to each body's subtree, about the W origin
  Eigen::VectorXd tau;  ///< inverse_dynamics: M vdot + h, in the layout of v
  Eigen::VectorXd h;    ///< nonlinear_effects: C(q, v) v + g(q), in the layout of v

  // mass_matrix(model, data)
  std::vector<Matrix6d> I_W_composite;  ///< spatial inertia of each subtree about the W origin
  Eigen::MatrixXd M;                    ///< joint-space mass matrix (6 + n) x (6 + n), T = v' M v / 2
};

}  // namespace dcmstress::model
