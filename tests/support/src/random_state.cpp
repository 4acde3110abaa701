#include "dcmstress/test/random_state.hpp"

#include <Eigen/Geometry>

namespace dcmstress::test {

Eigen::VectorXd random_configuration(const model::Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd q(model.nq());
  q.head<3>() = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
  Eigen::Quaterniond quat(unit(rng), unit(rng), unit(rng), unit(rng));
  q.segment<4>(3) = quat.normalized().coeffs();
  for (int k = 0; k < model.n_joints(); ++k) {
    const model::JointLimits& limits = model.joint_limits()[k];
    q[7 + k] = limits.lower + 0.5 * (unit(rng) + 1.0) * (limits.upper - limits.lower);
  }
  return q;
}

Eigen::VectorXd random_velocity(const model::Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd v(model.nv());
  for (auto& x : v) {
    x = unit(rng);
  }
  return v;
}

}  // namespace dcmstress::test
