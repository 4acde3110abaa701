#include "dcmstress/model/kinematics.hpp"

#include <cassert>

#include "dcmstress/model/configuration.hpp"

namespace dcmstress::model {

void forward_kinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  assert(q.size() == model.nq());
  const auto& bodies = model.bodies();
  data.X_W_body[0] = base_pose(q);
  for (std::size_t i = 1; i < bodies.size(); ++i) {
    const Body& body = bodies[i];
    const Eigen::Isometry3d X_W_joint = data.X_W_body[body.parent] * body.X_parent_joint;
    data.X_W_body[i].translation() = X_W_joint.translation();
    data.X_W_body[i].linear() =
        X_W_joint.linear() * Eigen::AngleAxisd(q[6 + static_cast<Eigen::Index>(i)], body.axis_B).toRotationMatrix();
    data.axis_W[i] = X_W_joint.linear() * body.axis_B;
  }
}

void forward_kinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& v) {
  assert(v.size() == model.nv());
  forward_kinematics(model, data, q);
  const auto& bodies = model.bodies();
  data.v_W_body[0] = v.head<3>();
  data.w_W_body[0] = v.segment<3>(3);
  for (std::size_t i = 1; i < bodies.size(); ++i) {
    const BodyId p = bodies[i].parent;
    const Eigen::Vector3d p_parent_body = data.X_W_body[i].translation() - data.X_W_body[p].translation();
    data.v_W_body[i] = data.v_W_body[p] + data.w_W_body[p].cross(p_parent_body);
    data.w_W_body[i] = data.w_W_body[p] + data.axis_W[i] * v[5 + static_cast<Eigen::Index>(i)];
  }
}

Eigen::Isometry3d frame_pose(const Model& model, const Data& data, FrameId frame) {
  const Frame& f = model.frames()[frame];
  return data.X_W_body[f.body] * f.X_body_frame;
}

Vector6d frame_velocity(const Model& model, const Data& data, FrameId frame) {
  const Frame& f = model.frames()[frame];
  const Eigen::Vector3d r_W = data.X_W_body[f.body].linear() * f.X_body_frame.translation();
  Vector6d V_W_frame;
  V_W_frame.head<3>() = data.v_W_body[f.body] + data.w_W_body[f.body].cross(r_W);
  V_W_frame.tail<3>() = data.w_W_body[f.body];
  return V_W_frame;
}

void frame_jacobian(const Model& model, const Data& data, FrameId frame, Eigen::Ref<Eigen::MatrixXd> J_W_frame) {
  assert(J_W_frame.rows() == 6 && J_W_frame.cols() == model.nv());
  const Frame& f = model.frames()[frame];
  const Eigen::Vector3d p_W_frame = data.X_W_body[f.body] * f.X_body_frame.translation();
  J_W_frame.setZero();
  J_W_frame.topLeftCorner<3, 3>().setIdentity();
  const Eigen::Vector3d r = p_W_frame - data.X_W_body[0].translation();
  // -[r]x
  J_W_frame.block<3, 3>(0, 3) << 0.0, r.z(), -r.y(), -r.z(), 0.0, r.x(), r.y(), -r.x(), 0.0;
  J_W_frame.block<3, 3>(3, 3).setIdentity();
  for (BodyId i = f.body; i != 0; i = model.bodies()[i].parent) {
    const auto col = static_cast<Eigen::Index>(5 + i);
    J_W_frame.block<3, 1>(0, col) = data.axis_W[i].cross(p_W_frame - data.X_W_body[i].translation());
    J_W_frame.block<3, 1>(3, col) = data.axis_W[i];
  }
}

}  // namespace dcmstress::model
