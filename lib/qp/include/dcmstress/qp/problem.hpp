#pragma once
/// @file
/// A dense, strictly convex quadratic program with equality and two-sided
/// inequality constraints:
///
///   minimise    1/2 x^T H x + g^T x
///   subject to  A_eq x = b_eq
///               lower <= C x <= upper
///
/// H symmetric positive definite (only its lower triangle is read). A bound
/// may be infinite (+-std::numeric_limits<double>::infinity()) to leave that
/// side open. The caller fills the fields in place; their sizes are fixed at
/// construction, so one Problem serves every control tick.

#include <Eigen/Core>

namespace dcmstress::qp {

struct Problem {
  /// A problem of n unknowns, n_eq equality and n_in two-sided inequality
  /// rows, zero-filled with open bounds. @throws std::invalid_argument if
  /// n < 1 or a count is negative.
  Problem(int n, int n_eq, int n_in);

  int n() const noexcept { return static_cast<int>(g.size()); }
  int n_eq() const noexcept { return static_cast<int>(b_eq.size()); }
  int n_in() const noexcept { return static_cast<int>(lower.size()); }

  Eigen::MatrixXd H;      ///< n x n, symmetric positive definite (lower triangle read)
  Eigen::VectorXd g;      ///< n
  Eigen::MatrixXd A_eq;   ///< n_eq x n
  Eigen::VectorXd b_eq;   ///< n_eq
  Eigen::MatrixXd C;      ///< n_in x n
  Eigen::VectorXd lower;  ///< n_in, may hold -infinity
  Eigen::VectorXd upper;  ///< n_in, may hold +infinity
};

}  // namespace dcmstress::qp
