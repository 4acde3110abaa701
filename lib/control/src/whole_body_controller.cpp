#include "dcmstress/control/whole_body_controller.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

#include "dcmstress/control/angles.hpp"
#include "dcmstress/model/center_of_mass.hpp"
#include "dcmstress/model/kinematics.hpp"

namespace dcmstress::control {
namespace {

model::FrameId require_frame(const model::Model& model, const std::string& name) {
  const auto id = model.find_frame(name);
  if (!id) throw std::invalid_argument("controller: the model has no frame '" + name + "'");
  return *id;
}

Eigen::Matrix3d yaw_matrix(double yaw) { return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

}  // namespace

Eigen::Vector3d orientation_error(const Eigen::Matrix3d& R_des, const Eigen::Matrix3d& R) noexcept {
  const Eigen::AngleAxisd aa(R_des * R.transpose());
  return aa.angle() * aa.axis();
}

WholeBodyController::WholeBodyController(const model::Model& model, const ControllerConfig& config,
                                         const Eigen::VectorXd& q_posture)
    : model_(model),
      gains_(config.gains),
      wrench_config_(config.wrench),
      foot_polygons_(config.foot_polygons),
      sole_{require_frame(model, config.frames.left_sole), require_frame(model, config.frames.right_sole)},
      torso_(require_frame(model, config.frames.torso)),
      q_posture_(q_posture),
      posture_mask_(Eigen::VectorXd::Ones(model.n_joints())),
      effort_limit_(model.n_joints()),
      J_(6, model.nv()),
      tau_(model.n_joints()) {
  if (q_posture.size() != model.nq()) throw std::invalid_argument("controller: q_posture must have size nq");
  for (int foot = 0; foot < 2; ++foot) {
    int first = model.n_joints(), last = -1;
    for (model::BodyId b = model.frames()[sole_[foot]].body; b != 0; b = model.bodies()[b].parent) {
      const int k = static_cast<int>(b) - 1;
      posture_mask_[k] = 0.0;
      first = std::min(first, k);
      last = std::max(last, k);
      ++leg_size_[foot];
    }
    if (leg_size_[foot] == 0 || last - first + 1 != leg_size_[foot])
      throw std::invalid_argument("controller: the joints of a leg must be contiguous in the joint order");
    leg_first_[foot] = first;
  }
  qdd_leg_.resize(std::max(leg_size_[0], leg_size_[1]));
  for (int k = 0; k < model.n_joints(); ++k) effort_limit_[k] = model.joint_limits()[k].effort;
}

void WholeBodyController::measure(const model::Data& data, MeasuredFrames& frames) const {
  for (int i = 0; i < 2; ++i) {
    frames.X_W_sole[i] = model::frame_pose(model_, data, sole_[i]);
    frames.V_W_sole[i] = model::frame_velocity(model_, data, sole_[i]);
  }
  frames.X_W_torso = model::frame_pose(model_, data, torso_);
  frames.V_W_torso = model::frame_velocity(model_, data, torso_);
}

void WholeBodyController::add_contact_wrench(const model::Data& data, model::FrameId sole, const FootWrench& w) {
  model::frame_jacobian(model_, data, sole, J_);
  model::Vector6d wrench;
  wrench << w.f_W, w.tau_W_sole;
  tau_.noalias() -= J_.rightCols(model_.n_joints()).transpose() * wrench;
}

void WholeBodyController::add_swing_task(const model::Data& data, int foot, const MeasuredFrames& frames,
                                         const SwingReference& ref) {
  constexpr double kDamping = 1e-3;  // damped least squares, away from singular legs
  const double kp = gains_.swing_frequency * gains_.swing_frequency, kd = 2.0 * gains_.swing_frequency;
  const Eigen::Vector3d p = frames.X_W_sole[foot].translation();
  const Eigen::Vector3d v = frames.V_W_sole[foot].head<3>();
  const Eigen::Vector3d w = frames.V_W_sole[foot].tail<3>();
  const Eigen::Vector3d e_R = orientation_error(yaw_matrix(ref.yaw), frames.X_W_sole[foot].linear());
  model::Vector6d a_W;
  a_W.head<3>() = ref.a_W + kp * (ref.p_W - p) + kd * (ref.v_W - v);
  a_W.tail<3>() = Eigen::Vector3d(0, 0, ref.yaw_acc) + kp * e_R + kd * (Eigen::Vector3d(0, 0, ref.yaw_rate) - w);

  model::frame_jacobian(model_, data, sole_[foot], J_);
  const int first = leg_first_[foot], size = leg_size_[foot];
  const auto J_leg = J_.middleCols(6 + first, size);
  model::Matrix6d A = J_leg * J_leg.transpose();
  A.diagonal().array() += kDamping;
  const model::Vector6d x = A.llt().solve(a_W);
  auto qdd = qdd_leg_.head(size);
  qdd.noalias() = J_leg.transpose() * x;
  tau_.segment(first, size).noalias() += data.M.block(6 + first, 6 + first, size, size) * qdd;
}

const Eigen::VectorXd& WholeBodyController::compute(const model::Data& data, const Eigen::VectorXd& q,
                                                    const Eigen::VectorXd& v, const MeasuredFrames& frames,
                                                    const WholeBodyTask& task) {
  const int n = model_.n_joints();
  tau_ = data.g.tail(n);

  // Torso orientation task: a moment about the CoM.
  const Eigen::Vector3d e_R = orientation_error(yaw_matrix(task.heading), frames.X_W_torso.linear());
  const Eigen::Vector3d M_W_com = gains_.torso_kp * e_R - gains_.torso_kd * frames.V_W_torso.tail<3>();

  std::array<SupportFoot, 2> feet;
  for (int i = 0; i < 2; ++i) {
    feet[i].p_W_sole = frames.X_W_sole[i].translation();
    feet[i].yaw = yaw_of(frames.X_W_sole[i].linear());
    feet[i].polygon = &foot_polygons_[i];
    feet[i].share_limit = task.contacts.share_limit[i];
  }
  wrenches_ = distribute_wrench(wrench_config_, task.F_W, M_W_com, data.p_W_com, feet);
  for (int i = 0; i < 2; ++i) {
    if (wrenches_.feet[i].share > 0.0) add_contact_wrench(data, sole_[i], wrenches_.feet[i]);
    if (task.contacts.swing_task[i]) add_swing_task(data, i, frames, task.swing);
  }

  const double w = gains_.posture_frequency;
  tau_.array() += posture_mask_.array() * data.M.diagonal().tail(n).array() *
                  (w * w * (q_posture_.tail(n) - q.tail(n)) - 2.0 * w * v.tail(n)).array();
  tau_ = tau_.cwiseMax(-effort_limit_).cwiseMin(effort_limit_);
  return tau_;
}

}  // namespace dcmstress::control
