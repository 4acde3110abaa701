#pragma once
/// @file
/// For the lib/sim tests and benchmarks: the joint-space standing controller
/// of a robot on both soles (PD about a stance plus lib/model's gravity
/// torques). TORO itself comes from tests/support (dcmstress/test/toro.hpp).

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "dcmstress/model/data.hpp"
#include "dcmstress/model/dynamics.hpp"
#include "dcmstress/model/kinematics.hpp"
#include "dcmstress/model/model.hpp"
#include "dcmstress/model/update.hpp"

namespace dcmstress::sim::test {

/// Joint-space standing control about q_ref for a robot on both soles:
/// tau = g_j(q) - sum_feet J_sole,j^T [0, 0, m g / 2, 0, 0, 0] + kp (q_ref - q) - kd qdot,
/// the first two terms lib/model's gravity torques with the weight shared
/// by the soles. Legs get `leg_kp`; every other joint kp = (omega^2) M_jj
/// (its own inertia at q_ref); kd = 2 sqrt(kp M_jj), capped at M_jj / dt so
/// that the explicit damping of light distal links stays stable.
class StandingController {
 public:
  StandingController(const model::Model& model, Eigen::VectorXd q_ref, double dt, double leg_kp = 1500.0,
                     double omega = 20.0)
      : model_(model),
        data_(model),
        q_ref_(std::move(q_ref)),
        left_sole_(*model.find_frame("l_sole")),
        right_sole_(*model.find_frame("r_sole")),
        J_(6, model.nv()) {
    const int n = model.n_joints();
    model::forward_kinematics(model_, data_, q_ref_);
    model::mass_matrix(model_, data_);
    kp_.resize(n);
    kd_.resize(n);
    for (int j = 0; j < n; ++j) {
      const std::string& name = model.joint_names()[j];
      const bool leg = (name.starts_with("l_") || name.starts_with("r_")) && name.find("_arm_") == std::string::npos;
      const double inertia = data_.M(6 + j, 6 + j);
      kp_[j] = leg ? leg_kp : omega * omega * inertia;
      kd_[j] = std::min(2.0 * std::sqrt(kp_[j] * inertia), inertia / dt);
    }
    tau_ref_ = torques(q_ref_, Eigen::VectorXd::Zero(model.nv()));
  }

  /// The PD with the gravity part taken at q_ref, computed once: nothing of
  /// lib/model runs per tick (for timing the simulator alone).
  Eigen::VectorXd torques_fixed_feedforward(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
    const int n = model_.n_joints();
    return tau_ref_ + kp_.cwiseProduct(q_ref_.tail(n) - q.tail(n)) - kd_.cwiseProduct(v.tail(n));
  }

  Eigen::VectorXd torques(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    model::update(model_, data_, q, v);
    const int n = model_.n_joints();
    Eigen::VectorXd tau = data_.g.tail(n) + kp_.cwiseProduct(q_ref_.tail(n) - q.tail(n)) - kd_.cwiseProduct(v.tail(n));
    const Eigen::Vector3d half_weight(0.0, 0.0, 0.5 * model_.total_mass() * model::kGravity);
    for (const model::FrameId sole : {left_sole_, right_sole_}) {
      model::frame_jacobian(model_, data_, sole, J_);
      tau -= J_.topRightCorner(3, n).transpose() * half_weight;
    }
    return tau;
  }

 private:
  const model::Model& model_;
  model::Data data_;
  Eigen::VectorXd q_ref_;
  model::FrameId left_sole_;
  model::FrameId right_sole_;
  Eigen::MatrixXd J_;
  Eigen::VectorXd kp_;       // Nm/rad
  Eigen::VectorXd kd_;       // Nm s/rad
  Eigen::VectorXd tau_ref_;  // Nm, the gravity part at q_ref
};

}  // namespace dcmstress::sim::test
