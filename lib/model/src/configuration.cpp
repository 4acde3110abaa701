#include "dcmstress/model/configuration.hpp"

#include <cassert>

namespace dcmstress::model {

Eigen::VectorXd neutral_configuration(const Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
  q[6] = 1.0;
  return q;
}

Eigen::Isometry3d base_pose(const Eigen::Ref<const Eigen::VectorXd>& q) {
  const Eigen::Quaterniond quat_W_base(q[6], q[3], q[4], q[5]);
  Eigen::Isometry3d X_W_base = Eigen::Isometry3d::Identity();
  X_W_base.linear() = quat_W_base.normalized().toRotationMatrix();
  X_W_base.translation() = q.head<3>();
  return X_W_base;
}

void set_base_pose(const Eigen::Isometry3d& X_W_base, Eigen::Ref<Eigen::VectorXd> q) {
  const Eigen::Quaterniond quat_W_base(X_W_base.rotation());
  q.head<3>() = X_W_base.translation();
  q.segment<4>(3) = quat_W_base.coeffs();  // Eigen stores (x, y, z, w)
}

void integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, double dt, Eigen::Ref<Eigen::VectorXd> q_out) {
  assert(q.size() == model.nq() && v.size() == model.nv() && q_out.size() == model.nq());
  const Eigen::Quaterniond quat_W_base(q[6], q[3], q[4], q[5]);
  const Eigen::Vector3d rotation_W = v.segment<3>(3) * dt;
  const double angle = rotation_W.norm();
  Eigen::Quaterniond step = Eigen::Quaterniond::Identity();
  if (angle > 0.0) {
    step = Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_W / angle));
  }
  const Eigen::Quaterniond quat_new = (step * quat_W_base).normalized();
  q_out.head<3>() = q.head<3>() + v.head<3>() * dt;
  q_out.tail(model.n_joints()) = q.tail(model.n_joints()) + v.tail(model.n_joints()) * dt;
  q_out.segment<4>(3) = quat_new.coeffs();
}

}  // namespace dcmstress::model
