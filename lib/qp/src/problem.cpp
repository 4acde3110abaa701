#include "dcmstress/qp/problem.hpp"

#include <limits>
#include <stdexcept>

namespace dcmstress::qp {

Problem::Problem(int n, int n_eq, int n_in) {
  if (n < 1 || n_eq < 0 || n_in < 0)
    throw std::invalid_argument("qp::Problem: sizes must be n >= 1, n_eq >= 0, n_in >= 0 (got " + std::to_string(n) +
                                ", " + std::to_string(n_eq) + ", " + std::to_string(n_in) + ")");
  constexpr double inf = std::numeric_limits<double>::infinity();
  H = Eigen::MatrixXd::Zero(n, n);
  g = Eigen::VectorXd::Zero(n);
  A_eq = Eigen::MatrixXd::Zero(n_eq, n);
  b_eq = Eigen::VectorXd::Zero(n_eq);
  C = Eigen::MatrixXd::Zero(n_in, n);
  lower = Eigen::VectorXd::Constant(n_in, -inf);
  upper = Eigen::VectorXd::Constant(n_in, inf);
}

}  // namespace dcmstress::qp
