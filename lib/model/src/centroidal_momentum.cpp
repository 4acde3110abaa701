#include "dcmstress/model/dynamics.hpp"

namespace dcmstress::model {

Vector6d centroidal_momentum(const Model& model, const Data& data) {
  const auto& bodies = model.bodies();
  Vector6d h_W = Vector6d::Zero();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Inertia& inertia = bodies[i].inertia;
    const Eigen::Matrix3d& R = data.X_W_body[i].linear();
    const Eigen::Vector3d r_W = R * inertia.p_B_com;
    const Eigen::Vector3d l_W = inertia.mass * (data.v_W_body[i] + data.w_W_body[i].cross(r_W));
    h_W.head<3>() += l_W;
    h_W.tail<3>() += (data.X_W_body[i].translation() + r_W - data.p_W_com).cross(l_W) +
                     R * (inertia.I_com_B * (R.transpose() * data.w_W_body[i]));
  }
  return h_W;
}

}  // namespace dcmstress::model
