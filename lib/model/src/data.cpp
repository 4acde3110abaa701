#include "dcmstress/model/data.hpp"

namespace dcmstress::model {

Data::Data(const Model& model)
    : X_W_body(model.bodies().size(), Eigen::Isometry3d::Identity()),
      axis_W(model.bodies().size(), Eigen::Vector3d::Zero()),
      v_W_body(model.bodies().size(), Eigen::Vector3d::Zero()),
      w_W_body(model.bodies().size(), Eigen::Vector3d::Zero()),
      mc_W_subtree(model.bodies().size(), Eigen::Vector3d::Zero()),
      g(Eigen::VectorXd::Zero(model.nv())),
      A_W_body(model.bodies().size(), Vector6d::Zero()),
      F_W_body(model.bodies().size(), Vector6d::Zero()),
      tau(Eigen::VectorXd::Zero(model.nv())),
      h(Eigen::VectorXd::Zero(model.nv())),
      I_W_composite(model.bodies().size(), Matrix6d::Zero()),
      M(Eigen::MatrixXd::Zero(model.nv(), model.nv())) {}

}  // namespace dcmstress::model
