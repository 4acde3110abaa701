#include "dcmstress/test/finite_difference.hpp"

#include <limits>

#include "dcmstress/model/configuration.hpp"

namespace dcmstress::test {

Eigen::VectorXd displaced(const model::Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double h) {
  Eigen::VectorXd out(model.nq());
  model::integrate(model, q, v, h, out);
  return out;
}

Eigen::Vector3d angular_difference(const Eigen::Matrix3d& R_plus, const Eigen::Matrix3d& R_minus, double h) {
  const Eigen::AngleAxisd delta(R_plus * R_minus.transpose());
  return delta.angle() * delta.axis() / (2.0 * h);
}

model::Vector6d central_quotient(const Eigen::Isometry3d& plus, const Eigen::Isometry3d& minus, double h) {
  model::Vector6d twist;
  twist.head<3>() = (plus.translation() - minus.translation()) / (2.0 * h);
  twist.tail<3>() = angular_difference(plus.linear(), minus.linear(), h);
  return twist;
}

double max_abs_difference(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& B) {
  if (A.rows() != B.rows() || A.cols() != B.cols()) return std::numeric_limits<double>::infinity();
  if (A.size() == 0) return 0.0;
  return (A - B).cwiseAbs().maxCoeff();
}

}  // namespace dcmstress::test
