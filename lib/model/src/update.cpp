#include "dcmstress/model/update.hpp"

#include "dcmstress/model/center_of_mass.hpp"
#include "dcmstress/model/dynamics.hpp"
#include "dcmstress/model/kinematics.hpp"

namespace dcmstress::model {

void update(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
            const Eigen::Ref<const Eigen::VectorXd>& v) {
  forward_kinematics(model, data, q, v);
  center_of_mass(model, data);
  generalized_gravity(model, data);
}

}  // namespace dcmstress::model
