#pragma once
/// @file
/// Shared by the lib/model tests: TORO with its sole frames, random states
/// and finite-difference helpers.

#include <array>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dcmstress/model/configuration.hpp"
#include "dcmstress/model/model.hpp"
#include "dcmstress/model/urdf_loader.hpp"

namespace dcmstress::model::test {

/// TORO with the sole frames of robots/toro/robot.toml (the tests run in the source root).
inline Model load_toro() {
  Eigen::Isometry3d X_foot_sole = Eigen::Isometry3d::Identity();
  X_foot_sole.translation() = Eigen::Vector3d(0.04, 0.0, -0.08);
  const std::array<FrameSpec, 2> soles{FrameSpec{"l_sole", "l_foot", X_foot_sole},
                                       FrameSpec{"r_sole", "r_foot", X_foot_sole}};
  return build_model("robots/toro/toro.urdf", soles);
}

/// A random configuration: base anywhere within 1 m, any orientation, joints
/// uniform within their limits.
inline Eigen::VectorXd random_configuration(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd q(model.nq());
  q.head<3>() = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
  Eigen::Quaterniond quat(unit(rng), unit(rng), unit(rng), unit(rng));
  q.segment<4>(3) = quat.normalized().coeffs();
  for (int k = 0; k < model.n_joints(); ++k) {
    const JointLimits& limits = model.joint_limits()[k];
    q[7 + k] = limits.lower + 0.5 * (unit(rng) + 1.0) * (limits.upper - limits.lower);
  }
  return q;
}

/// A random generalized velocity with entries in [-1, 1].
inline Eigen::VectorXd random_velocity(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd v(model.nv());
  for (auto& x : v) {
    x = unit(rng);
  }
  return v;
}

/// q (+) v h.
inline Eigen::VectorXd displaced(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                 double h) {
  Eigen::VectorXd out(model.nq());
  integrate(model, q, v, h, out);
  return out;
}

/// Rotation vector of R_plus R_minus' over 2h: the central difference of an
/// orientation, as an angular velocity in W.
inline Eigen::Vector3d angular_difference(const Eigen::Matrix3d& R_plus, const Eigen::Matrix3d& R_minus, double h) {
  const Eigen::AngleAxisd delta(R_plus * R_minus.transpose());
  return delta.angle() * delta.axis() / (2.0 * h);
}

}  // namespace dcmstress::model::test
