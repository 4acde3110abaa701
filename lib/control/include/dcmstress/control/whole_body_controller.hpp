#pragma once
/// @file
/// Whole-body torque control on lib/model: a Jacobian-transpose momentum
/// controller in the shape of docs/controller.md.
///
///   tau = g_j(q) - sum_feet J_sole,j^T w_foot              (contact wrenches)
///       + M_ll J_l^+ (a_ref + K_p e + K_d edot)            (swing-foot task)
///       + diag(M_jj) (w^2 (q_nom - q) - 2 w qdot)           (posture, joints off the legs)
/// clamped to the URDF effort limits. w_foot is the wrench distribution of the
/// desired CoM force (DCM law) and the torso moment over the loaded feet.
/// The swing foot is driven by inverse dynamics of its own leg: the desired
/// sole acceleration is mapped to leg joint accelerations through the
/// damped least-squares inverse J_l^+ of the leg's block of the sole
/// Jacobian and to torques through the leg's block M_ll of the mass matrix
/// (base motion and velocity products neglected). Gains given as natural
/// frequencies act the same on every joint and foot, however light: a PD in
/// torque units on a light distal joint is unstable at 1 kHz.

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dcmstress/control/contact_schedule.hpp"
#include "dcmstress/control/controller_config.hpp"
#include "dcmstress/control/swing_trajectory.hpp"
#include "dcmstress/control/wrench_distribution.hpp"
#include "dcmstress/model/data.hpp"
#include "dcmstress/model/model.hpp"

namespace dcmstress::control {

/// What the whole-body controller is asked to do in one tick.
struct WholeBodyTask {
  Eigen::Vector3d F_W = Eigen::Vector3d::Zero();  ///< N, desired total contact force on the robot
  double heading = 0.0;                           ///< rad, desired torso yaw
  ContactState contacts;
  SwingReference swing;  ///< for the foot whose swing_task is set
};

/// The measured frames the controller uses, from one model update.
struct MeasuredFrames {
  std::array<Eigen::Isometry3d, 2> X_W_sole{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  std::array<model::Vector6d, 2> V_W_sole{model::Vector6d::Zero(), model::Vector6d::Zero()};
  Eigen::Isometry3d X_W_torso = Eigen::Isometry3d::Identity();
  model::Vector6d V_W_torso = model::Vector6d::Zero();
};

class WholeBodyController {
 public:
  /// q_posture: the nominal configuration (7 + n) the posture task holds.
  /// @throws std::invalid_argument if a frame of config.frames is missing.
  WholeBodyController(const model::Model& model, const ControllerConfig& config, const Eigen::VectorXd& q_posture);

  /// Reads the frames from data (after model::update).
  void measure(const model::Data& data, MeasuredFrames& frames) const;

  /// Joint torques (n) for the task; data must be updated at (q, v).
  /// Allocation-free.
  const Eigen::VectorXd& compute(const model::Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                 const MeasuredFrames& frames, const WholeBodyTask& task);

  /// The wrench distribution of the last compute().
  const WrenchDistribution& wrenches() const noexcept { return wrenches_; }

 private:
  void add_contact_wrench(const model::Data& data, model::FrameId sole, const FootWrench& w);
  void add_swing_task(const model::Data& data, int foot, const MeasuredFrames& frames, const SwingReference& ref);

  const model::Model& model_;
  Gains gains_;
  WrenchDistributionConfig wrench_config_;
  std::array<dcm::ConvexPolygon, 2> foot_polygons_;
  std::array<model::FrameId, 2> sole_;
  model::FrameId torso_;
  Eigen::VectorXd q_posture_;
  Eigen::VectorXd posture_mask_;        ///< 1 for joints off the legs, 0 on a leg (size n)
  std::array<int, 2> leg_first_{0, 0};  ///< first joint index of each leg
  std::array<int, 2> leg_size_{0, 0};   ///< joints of each leg (contiguous in the joint order)
  Eigen::VectorXd qdd_leg_;             ///< rad/s^2 workspace
  Eigen::VectorXd effort_limit_;        ///< N m (size n)
  Eigen::MatrixXd J_;                   ///< 6 x (6 + n) workspace
  Eigen::VectorXd tau_;                 ///< N m (size n)
  WrenchDistribution wrenches_;
};

/// Rotation vector (axis * angle, world frame) from R to R_des: R_des = exp([e]x) R.
Eigen::Vector3d orientation_error(const Eigen::Matrix3d& R_des, const Eigen::Matrix3d& R) noexcept;

}  // namespace dcmstress::control
