#include "dcmstress/model/dynamics.hpp"

namespace dcmstress::model {

double potential_energy(const Model& model, const Data& data) {
  return model.total_mass() * kGravity * data.p_W_com.z();
}

void generalized_gravity(const Model& model, Data& data) {
  const auto& bodies = model.bodies();
  const Eigen::Vector3d f_W(0.0, 0.0, model.total_mass() * kGravity);
  data.g.head<3>() = f_W;
  data.g.segment<3>(3) = (data.p_W_com - data.X_W_body[0].translation()).cross(f_W);
  for (std::size_t i = 1; i < bodies.size(); ++i) {
    const Eigen::Vector3d mr = data.mc_W_subtree[i] - bodies[i].subtree_mass * data.X_W_body[i].translation();
    // a . (mr x [0, 0, g])
    data.g[static_cast<Eigen::Index>(5 + i)] = kGravity * (data.axis_W[i].x() * mr.y() - data.axis_W[i].y() * mr.x());
  }
}

}  // namespace dcmstress::model
