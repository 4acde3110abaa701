#include "dcmstress/control/task_accelerations.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

#include "dcmstress/model/dynamics.hpp"
#include "dcmstress/model/kinematics.hpp"

namespace dcmstress::control {
namespace {

model::FrameId require_frame(const model::Model& model, const std::string& name) {
  const auto id = model.find_frame(name);
  if (!id) throw std::invalid_argument("controller: the model has no frame '" + name + "'");
  return *id;
}

/// Acceleration of a critically damped second-order error at natural frequency w.
Eigen::Vector3d pd_acceleration(double w, const Eigen::Vector3d& e, const Eigen::Vector3d& edot) {
  return w * w * e + 2.0 * w * edot;
}

}  // namespace

Eigen::Vector3d orientation_error(const Eigen::Matrix3d& R_des, const Eigen::Matrix3d& R) noexcept {
  const Eigen::AngleAxisd aa(R_des * R.transpose());
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d yaw_matrix(double yaw) { return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

TaskAccelerations::TaskAccelerations(const model::Model& model, const ControllerConfig& config,
                                     const Eigen::VectorXd& q_posture, double stance_damping)
    : model_(model),
      gains_(config.gains),
      stance_damping_(stance_damping),
      sole_{require_frame(model, config.frames.left_sole), require_frame(model, config.frames.right_sole)},
      torso_(require_frame(model, config.frames.torso)),
      q_posture_(q_posture),
      posture_mask_(Eigen::VectorXd::Ones(model.n_joints())),
      J_sole_{Eigen::MatrixXd::Zero(6, model.nv()), Eigen::MatrixXd::Zero(6, model.nv())},
      J_torso_(Eigen::MatrixXd::Zero(6, model.nv())),
      u_(model.nv()),
      B_(model.nv(), 6) {
  if (q_posture.size() != model.nq()) throw std::invalid_argument("controller: q_posture must have size nq");
  for (int foot = 0; foot < 2; ++foot) {
    int first = model.n_joints(), last = -1, size = 0;
    for (model::BodyId b = model.frames()[sole_[foot]].body; b != 0; b = model.bodies()[b].parent) {
      const int k = static_cast<int>(b) - 1;
      posture_mask_[k] = 0.0;
      first = std::min(first, k);
      last = std::max(last, k);
      ++size;
    }
    if (size != kLegJoints || last - first + 1 != size)
      throw std::invalid_argument("controller: each leg must have 6 joints, contiguous in the joint order");
    leg_first_[foot] = first;
  }
  for (model::BodyId b = model.frames()[torso_].body; b != 0; b = model.bodies()[b].parent)
    if (posture_mask_[static_cast<int>(b) - 1] == 0.0)
      throw std::invalid_argument("controller: the torso frame must not hang on a leg");
}

void TaskAccelerations::measure(const model::Data& data, MeasuredFrames& frames) const {
  for (int i = 0; i < 2; ++i) {
    frames.X_W_sole[i] = model::frame_pose(model_, data, sole_[i]);
    frames.V_W_sole[i] = model::frame_velocity(model_, data, sole_[i]);
  }
  frames.X_W_torso = model::frame_pose(model_, data, torso_);
  frames.V_W_torso = model::frame_velocity(model_, data, torso_);
}

model::Vector6d TaskAccelerations::sole_acceleration(const model::Data& data, int foot, const MeasuredFrames& frames,
                                                     const WholeBodyTask& task) const {
  model::Vector6d a_W = -model::frame_acceleration(model_, data, sole_[foot]);  // minus Jdot v
  if (!task.contacts.swing_task[foot]) {                                        // a stance sole stays still
    if (stance_damping_ > 0.0) a_W -= stance_damping_ * frames.V_W_sole[foot];
    return a_W;
  }
  const SwingReference& ref = task.swing;
  const double w = gains_.swing_frequency;
  const Eigen::Vector3d e_R = orientation_error(yaw_matrix(ref.yaw), frames.X_W_sole[foot].linear());
  a_W.head<3>() += ref.a_W + pd_acceleration(w, ref.p_W - frames.X_W_sole[foot].translation(),
                                             ref.v_W - frames.V_W_sole[foot].head<3>());
  a_W.tail<3>() += Eigen::Vector3d(0, 0, ref.yaw_acc) +
                   pd_acceleration(w, e_R, Eigen::Vector3d(0, 0, ref.yaw_rate) - frames.V_W_sole[foot].tail<3>());
  return a_W;
}

void TaskAccelerations::update(const model::Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                               const MeasuredFrames& frames, const WholeBodyTask& task) {
  const int n = model_.n_joints();
  // Joints off the legs: posture PD; legs: their sole equations.
  const double wp = gains_.posture_frequency;
  u_.tail(n) = posture_mask_.array() * (wp * wp * (q_posture_.tail(n) - q.tail(n)) - 2.0 * wp * v.tail(n)).array();

  constexpr double kDamping = 1e-6;  // damped least squares, away from singular legs
  B_.setZero();
  B_.topRows<6>().setIdentity();
  u_.head<6>().setZero();
  for (int foot = 0; foot < 2; ++foot) {
    model::frame_jacobian(model_, data, sole_[foot], J_sole_[foot]);
    const int first = 6 + leg_first_[foot];
    const LegMatrix J_leg = J_sole_[foot].middleCols<kLegJoints>(first);
    model::Matrix6d A = J_leg * J_leg.transpose();
    A.diagonal().array() += kDamping;
    const Eigen::LLT<model::Matrix6d> llt(A);
    // qdd_leg = J_leg^+ (a - J_base a_b): the sole equation of this leg.
    u_.segment<kLegJoints>(first).noalias() =
        J_leg.transpose() * llt.solve(sole_acceleration(data, foot, frames, task));
    const model::Matrix6d J_base = J_sole_[foot].leftCols<6>();
    B_.middleRows<kLegJoints>(first).noalias() = -J_leg.transpose() * llt.solve(J_base);
  }
  model::frame_jacobian(model_, data, torso_, J_torso_);
}

Eigen::Vector3d TaskAccelerations::torso_desired(const MeasuredFrames& frames, const WholeBodyTask& task) const {
  const Eigen::Vector3d e_R = orientation_error(yaw_matrix(task.heading), frames.X_W_torso.linear());
  return pd_acceleration(gains_.torso_frequency, e_R, -frames.V_W_torso.tail<3>());
}

Eigen::Vector3d TaskAccelerations::torso_base_acceleration(const model::Data& data, const MeasuredFrames& frames,
                                                           const WholeBodyTask& task) const {
  const int n = model_.n_joints();
  return torso_desired(frames, task) - model::frame_acceleration(model_, data, torso_).tail<3>() -
         J_torso_.bottomRows<3>().rightCols(n) * u_.tail(n);
}

Eigen::Vector3d TaskAccelerations::torso_drift(const model::Data& data) const {
  return model::frame_acceleration(model_, data, torso_).tail<3>() + J_torso_.bottomRows<3>() * u_;
}

}  // namespace dcmstress::control
