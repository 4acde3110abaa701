#pragma once
/// @file
/// Whole-body torque control on lib/model: contact-consistent inverse
/// dynamics of the floating base, with the contact wrenches from the wrench
/// distribution (docs/controller.md, "The whole-body controller").
///
/// Each tick, with vdot = [a_W_base; alpha_W_base; qdd] (layout of v):
///  1. task accelerations: the joints off the legs follow a posture PD, the
///     torso's angular acceleration an orientation PD, every stance sole
///     stays still (J vdot + Jdot v = 0) and the swing sole follows its
///     reference (J vdot + Jdot v = a_ref + K_p e + K_d edot). Each leg then
///     has 6 joints for 6 sole equations, so vdot = u + B a_b is affine in
///     the base acceleration a_b.
///  2. the base rows of M vdot + h must equal the desired total contact
///     force F (DCM law): this fixes a_W_base; the same rows then give the
///     moment the contacts must supply, the swing leg's reaction included.
///  3. the wrench distribution places that force and moment on the feet,
///     saturating where the support cannot carry them (the ankle strategy's
///     limit).
///  4. the base rows with the distributed wrenches give the base
///     acceleration the robot will actually have, and
///        tau = (M vdot + h)_joints - sum_feet J_sole,j^T w_foot,
///     clamped to the URDF effort limits.
/// Gains given as natural frequencies act alike on every joint and foot,
/// however light: a PD in torque units on a light distal joint is unstable
/// at 1 kHz.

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
  /// @throws std::invalid_argument if a frame of config.frames is missing, a
  /// leg does not have 6 contiguous joints, or the torso hangs on a leg.
  WholeBodyController(const model::Model& model, const ControllerConfig& config, const Eigen::VectorXd& q_posture);

  /// Reads the frames from data (after model::update).
  void measure(const model::Data& data, MeasuredFrames& frames) const;

  /// Joint torques (n) for the task; data must hold model::update,
  /// model::mass_matrix and model::nonlinear_effects at (q, v).
  /// Allocation-free.
  const Eigen::VectorXd& compute(const model::Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                 const MeasuredFrames& frames, const WholeBodyTask& task);

  /// The wrench distribution of the last compute().
  const WrenchDistribution& wrenches() const noexcept { return wrenches_; }

  /// The acceleration (layout of v) the last compute() expects the robot to
  /// have: its torques with the distributed wrenches give M vdot + h.
  const Eigen::VectorXd& expected_acceleration() const noexcept { return vdot_; }

 private:
  static constexpr int kLegJoints = 6;
  using LegMatrix = Eigen::Matrix<double, kLegJoints, 6>;

  model::Vector6d sole_acceleration(const model::Data& data, int foot, const MeasuredFrames& frames,
                                    const WholeBodyTask& task) const;
  void solve_legs(const model::Data& data, const MeasuredFrames& frames, const WholeBodyTask& task);

  const model::Model& model_;
  Gains gains_;
  WrenchDistributionConfig wrench_config_;
  std::array<dcm::ConvexPolygon, 2> foot_polygons_;
  std::array<model::FrameId, 2> sole_;
  model::FrameId torso_;
  Eigen::VectorXd q_posture_;
  Eigen::VectorXd posture_mask_;           ///< 1 for joints off the legs, 0 on a leg (size n)
  std::array<int, 2> leg_first_{0, 0};     ///< first joint index of each leg (contiguous)
  Eigen::VectorXd effort_limit_;           ///< N m (size n)
  std::array<Eigen::MatrixXd, 2> J_sole_;  ///< 6 x (6 + n) workspaces, J_W_sole
  Eigen::MatrixXd J_torso_;                ///< 6 x (6 + n) workspace
  Eigen::VectorXd u_;                      ///< vdot at a_b = 0 (size 6 + n)
  Eigen::MatrixXd B_;                      ///< d vdot / d a_b ((6 + n) x 6)
  model::Matrix6d MB_;                     ///< base rows of M times B
  Eigen::VectorXd vdot_;                   ///< (size 6 + n)
  Eigen::VectorXd tau_full_;               ///< M vdot + h (size 6 + n)
  Eigen::VectorXd tau_;                    ///< N m (size n)
  WrenchDistribution wrenches_;
};

/// Rotation vector (axis * angle, world frame) from R to R_des: R_des = exp([e]x) R.
Eigen::Vector3d orientation_error(const Eigen::Matrix3d& R_des, const Eigen::Matrix3d& R) noexcept;

}  // namespace dcmstress::control
