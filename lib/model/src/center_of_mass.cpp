#include "dcmstress/model/center_of_mass.hpp"

#include <cassert>

namespace dcmstress::model {

void center_of_mass(const Model& model, Data& data) {
  const auto& bodies = model.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    data.mc_W_subtree[i] = bodies[i].inertia.mass * (data.X_W_body[i] * bodies[i].inertia.p_B_com);
  }
  for (std::size_t i = bodies.size() - 1; i > 0; --i) {
    data.mc_W_subtree[bodies[i].parent] += data.mc_W_subtree[i];
  }
  data.p_W_com = data.mc_W_subtree[0] / model.total_mass();
}

Eigen::Vector3d com_velocity(const Model& model, const Data& data) {
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  const auto& bodies = model.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Eigen::Vector3d r_W = data.X_W_body[i].linear() * bodies[i].inertia.p_B_com;
    momentum += bodies[i].inertia.mass * (data.v_W_body[i] + data.w_W_body[i].cross(r_W));
  }
  return momentum / model.total_mass();
}

void com_jacobian(const Model& model, const Data& data, Eigen::Ref<Eigen::MatrixXd> J_W_com) {
  assert(J_W_com.rows() == 3 && J_W_com.cols() == model.nv());
  const auto& bodies = model.bodies();
  const double m = model.total_mass();
  J_W_com.leftCols<3>().setIdentity();
  const Eigen::Vector3d r = data.p_W_com - data.X_W_body[0].translation();
  // -[r]x
  J_W_com.block<3, 3>(0, 3) << 0.0, r.z(), -r.y(), -r.z(), 0.0, r.x(), r.y(), -r.x(), 0.0;
  for (std::size_t i = 1; i < bodies.size(); ++i) {
    const Eigen::Vector3d mr = data.mc_W_subtree[i] - bodies[i].subtree_mass * data.X_W_body[i].translation();
    J_W_com.col(static_cast<Eigen::Index>(5 + i)) = data.axis_W[i].cross(mr) / m;
  }
}

}  // namespace dcmstress::model
