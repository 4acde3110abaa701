#include "dcmstress/control/whole_body_controller.hpp"

#include <Eigen/LU>

#include "dcmstress/control/angles.hpp"

namespace dcmstress::control {

WholeBodyController::WholeBodyController(const model::Model& model, const ControllerConfig& config,
                                         const Eigen::VectorXd& q_posture)
    : model_(model),
      tasks_(model, config, q_posture),
      wrench_config_(config.wrench),
      foot_polygons_(config.foot_polygons),
      effort_limit_(model.n_joints()),
      vdot_(Eigen::VectorXd::Zero(model.nv())),
      tau_full_(model.nv()),
      tau_(model.n_joints()) {
  for (int k = 0; k < model.n_joints(); ++k) effort_limit_[k] = model.joint_limits()[k].effort;
}

// Floating-base inverse dynamics M vdot + h = [0; tau] + sum J_sole^T w_foot
// with the contact constraints of the stance soles (docs/controller.md).
const Eigen::VectorXd& WholeBodyController::compute(const model::Data& data, const Eigen::VectorXd& q,
                                                    const Eigen::VectorXd& v, const MeasuredFrames& frames,
                                                    const WholeBodyTask& task) {
  const int n = model_.n_joints();

  // 1. The task accelerations, and the torso orientation through the base's.
  tasks_.update(data, q, v, frames, task);
  const Eigen::VectorXd& u = tasks_.u();
  const Eigen::MatrixXd& B = tasks_.B();
  const Eigen::Vector3d alpha_W_base = tasks_.torso_base_acceleration(data, frames, task);

  // 2. The base's linear acceleration that gives the desired total force.
  const auto M_base = data.M.topRows<6>();
  MB_.noalias() = M_base * B;
  const model::Vector6d Mu_h = M_base * u + data.h.head<6>();
  const Eigen::Matrix3d MB_lin = MB_.topLeftCorner<3, 3>();
  const Eigen::Vector3d a_W_base =
      MB_lin.partialPivLu().solve(task.F_W - Mu_h.head<3>() - MB_.topRightCorner<3, 3>() * alpha_W_base);
  model::Vector6d a_b;
  a_b << a_W_base, alpha_W_base;
  const model::Vector6d W_required = Mu_h + MB_ * a_b;  // [force; moment about the base origin]
  const Eigen::Vector3d p_W_base = data.X_W_body[0].translation();
  const Eigen::Vector3d M_W_com = W_required.tail<3>() - (data.p_W_com - p_W_base).cross(task.F_W);

  // 3. The wrenches the feet can supply.
  std::array<SupportFoot, 2> feet;
  for (int i = 0; i < 2; ++i) {
    feet[i].p_W_sole = frames.X_W_sole[i].translation();
    feet[i].yaw = yaw_of(frames.X_W_sole[i].linear());
    feet[i].polygon = &foot_polygons_[i];
    feet[i].share_limit = task.contacts.share_limit[i];
  }
  wrenches_ = distribute_wrench(wrench_config_, task.F_W, M_W_com, data.p_W_com, feet);

  // 4. The acceleration those wrenches give, and the torques that go with it.
  model::Vector6d W_contacts = model::Vector6d::Zero();
  std::array<model::Vector6d, 2> w_foot;
  for (int i = 0; i < 2; ++i) {
    w_foot[i] << wrenches_.feet[i].f_W, wrenches_.feet[i].tau_W_sole;
    W_contacts.noalias() += tasks_.J_W_sole(i).leftCols<6>().transpose() * w_foot[i];
  }
  a_b = MB_.partialPivLu().solve(W_contacts - Mu_h);
  vdot_ = u;
  vdot_.noalias() += B * a_b;
  tau_full_ = data.h;
  tau_full_.noalias() += data.M * vdot_;
  tau_ = tau_full_.tail(n);
  for (int i = 0; i < 2; ++i) tau_.noalias() -= tasks_.J_W_sole(i).rightCols(n).transpose() * w_foot[i];
  tau_ = tau_.cwiseMax(-effort_limit_).cwiseMin(effort_limit_);
  return tau_;
}

}  // namespace dcmstress::control
