#pragma once
/// @file
/// The joint accelerations that meet the kinematic tasks, as an affine
/// function of the floating base's acceleration (docs/controller.md, "The
/// whole-body controller"): both whole-body controllers start from it.
///
/// With vdot = [a_W_base; alpha_W_base; qdd] (layout of v), the joints off
/// the legs follow a posture PD, every stance sole stays still
/// (J vdot + Jdot v = -K_d V_sole, the stance damping) and the swing sole
/// follows its reference (J vdot + Jdot v = a_ref + K_p e + K_d edot). Each
/// leg has 6 joints for 6 sole equations, so
///   vdot = u + B a_b,
/// a_b = [a_W_base; alpha_W_base]. The torso's orientation PD is one choice
/// of alpha_W_base (torso_base_acceleration).

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dcmstress/control/contact_schedule.hpp"
#include "dcmstress/control/controller_config.hpp"
#include "dcmstress/control/swing_trajectory.hpp"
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

class TaskAccelerations {
 public:
  static constexpr int kLegJoints = 6;

  /// q_posture: the nominal configuration (7 + n) the posture task holds;
  /// stance_damping: 1/s, K_d of the stance soles (0: J vdot + Jdot v = 0).
  /// @throws std::invalid_argument if a frame of config.frames is missing, a
  /// leg does not have 6 contiguous joints, or the torso hangs on a leg.
  TaskAccelerations(const model::Model& model, const ControllerConfig& config, const Eigen::VectorXd& q_posture,
                    double stance_damping = 0.0);

  /// Reads the frames from data (after model::update).
  void measure(const model::Data& data, MeasuredFrames& frames) const;

  /// u and B for the task; data must hold model::update at (q, v).
  /// Also computes the sole and torso Jacobians. Allocation-free.
  void update(const model::Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const MeasuredFrames& frames,
              const WholeBodyTask& task);

  /// rad/s^2, the base angular acceleration that gives the torso its
  /// orientation PD (after update()). Allocation-free.
  Eigen::Vector3d torso_base_acceleration(const model::Data& data, const MeasuredFrames& frames,
                                          const WholeBodyTask& task) const;
  /// rad/s^2, the torso's angular acceleration at a_b = 0 (after update()).
  Eigen::Vector3d torso_drift(const model::Data& data) const;
  /// rad/s^2, the torso orientation PD's desired angular acceleration.
  Eigen::Vector3d torso_desired(const MeasuredFrames& frames, const WholeBodyTask& task) const;

  const Eigen::VectorXd& u() const noexcept { return u_; }                            ///< vdot at a_b = 0 (size 6 + n)
  const Eigen::MatrixXd& B() const noexcept { return B_; }                            ///< d vdot / d a_b ((6 + n) x 6)
  const Eigen::MatrixXd& J_W_sole(int foot) const noexcept { return J_sole_[foot]; }  ///< 6 x (6 + n)
  const Eigen::MatrixXd& J_W_torso() const noexcept { return J_torso_; }              ///< 6 x (6 + n)
  int leg_first(int foot) const noexcept { return leg_first_[foot]; }                 ///< first joint of the leg
  const Gains& gains() const noexcept { return gains_; }
  const Eigen::VectorXd& q_posture() const noexcept { return q_posture_; }

 private:
  using LegMatrix = Eigen::Matrix<double, kLegJoints, 6>;

  model::Vector6d sole_acceleration(const model::Data& data, int foot, const MeasuredFrames& frames,
                                    const WholeBodyTask& task) const;

  const model::Model& model_;
  Gains gains_;
  double stance_damping_;
  std::array<model::FrameId, 2> sole_;
  model::FrameId torso_;
  Eigen::VectorXd q_posture_;
  Eigen::VectorXd posture_mask_;           ///< 1 for joints off the legs, 0 on a leg (size n)
  std::array<int, 2> leg_first_{0, 0};     ///< first joint index of each leg (contiguous)
  std::array<Eigen::MatrixXd, 2> J_sole_;  ///< 6 x (6 + n) workspaces, J_W_sole
  Eigen::MatrixXd J_torso_;                ///< 6 x (6 + n) workspace
  Eigen::VectorXd u_;                      ///< vdot at a_b = 0 (size 6 + n)
  Eigen::MatrixXd B_;                      ///< d vdot / d a_b ((6 + n) x 6)
};

/// Rotation vector (axis * angle, world frame) from R to R_des: R_des = exp([e]x) R.
Eigen::Vector3d orientation_error(const Eigen::Matrix3d& R_des, const Eigen::Matrix3d& R) noexcept;

/// rad, the rotation of yaw about z.
Eigen::Matrix3d yaw_matrix(double yaw);

}  // namespace dcmstress::control
