#pragma once
/// @file
/// Whole-body torque control on lib/model: contact-consistent inverse
/// dynamics of the floating base, with the contact wrenches from the wrench
/// distribution (docs/controller.md, "The whole-body controller").
///
/// Each tick, with vdot = [a_W_base; alpha_W_base; qdd] (layout of v):
///  1. task accelerations (task_accelerations.hpp): vdot = u + B a_b, and
///     the torso's orientation PD fixes alpha_W_base.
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

#include "dcmstress/control/controller_config.hpp"
#include "dcmstress/control/task_accelerations.hpp"
#include "dcmstress/control/wrench_distribution.hpp"
#include "dcmstress/model/data.hpp"
#include "dcmstress/model/model.hpp"

namespace dcmstress::control {

class WholeBodyController {
 public:
  /// q_posture: the nominal configuration (7 + n) the posture task holds.
  /// @throws std::invalid_argument if a frame of config.frames is missing, a
  /// leg does not have 6 contiguous joints, or the torso hangs on a leg.
  WholeBodyController(const model::Model& model, const ControllerConfig& config, const Eigen::VectorXd& q_posture);

  /// Reads the frames from data (after model::update).
  void measure(const model::Data& data, MeasuredFrames& frames) const { tasks_.measure(data, frames); }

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
  const model::Model& model_;
  TaskAccelerations tasks_;
  WrenchDistributionConfig wrench_config_;
  std::array<dcm::ConvexPolygon, 2> foot_polygons_;
  Eigen::VectorXd effort_limit_;  ///< N m (size n)
  model::Matrix6d MB_;            ///< base rows of M times B
  Eigen::VectorXd vdot_;          ///< (size 6 + n)
  Eigen::VectorXd tau_full_;      ///< M vdot + h (size 6 + n)
  Eigen::VectorXd tau_;           ///< N m (size n)
  WrenchDistribution wrenches_;
};

}  // namespace dcmstress::control
