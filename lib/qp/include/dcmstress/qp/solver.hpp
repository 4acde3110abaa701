#pragma once
/// @file
/// The dual active-set method of Goldfarb and Idnani for the strictly convex
/// QP of problem.hpp (D. Goldfarb, A. Idnani, "A numerically stable dual
/// method for solving strictly convex quadratic programs", Mathematical
/// Programming 27, 1983; docs/qp.md).
///
/// It starts from the unconstrained minimum -H^-1 g, adds the equalities,
/// then repeatedly the most violated inequality, each time stepping in the
/// primal and dual spaces so that every iterate is optimal for the
/// constraints it has made active, dropping constraints whose multiplier
/// would turn negative. The active set is kept as J = L^-T Q and R, with
/// H = L L^T and L^-1 N = Q [R; 0] for the active normals N, updated by
/// Givens rotations: O(n^2) per change. A constraint that cannot be added
/// because no step in either space reduces its violation proves the problem
/// infeasible.
///
/// The multipliers satisfy, at Status::Optimal,
///   H x + g = A_eq^T y + C^T z,
///   z_i > 0 only where C_i x = lower_i, z_i < 0 only where C_i x = upper_i.
///
/// Sized at construction for one problem size; solve() then allocates
/// nothing.

#include <cstdint>
#include <string_view>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "dcmstress/qp/problem.hpp"

namespace dcmstress::qp {

enum class Status : std::uint8_t {
  Optimal,        ///< every constraint holds within the tolerance; x is the minimiser
  Infeasible,     ///< the constraints contradict each other (or a lower bound exceeds its upper bound)
  NotConvex,      ///< H (plus the regularisation) is not positive definite
  MaxIterations,  ///< the iteration limit was reached first
  InvalidInput,   ///< a non-finite number in H, g, A_eq, b_eq or C, or a NaN bound
};

std::string_view to_string(Status status) noexcept;

struct Settings {
  double feasibility_tolerance = 1e-9;  ///< a row counts as satisfied within this distance
                                        ///< (violation divided by the row's norm, units of x)
  double regularization = 0.0;          ///< added to H's diagonal before factorising
  int max_iterations = 0;               ///< active-set changes allowed; 0: 10 (n + n_eq + 2 n_in)
};

/// What solve() returns. On a status other than Optimal, x holds the last
/// iterate: the minimiser subject to the constraints made active so far (all
/// equalities, if the equalities are consistent), and the multipliers belong
/// to that iterate.
struct Solution {
  Status status = Status::InvalidInput;
  Eigen::VectorXd x;     ///< n
  Eigen::VectorXd y_eq;  ///< n_eq, multipliers of the equalities
  Eigen::VectorXd z_in;  ///< n_in, multipliers of the inequality rows (sign: which bound)
  double objective = 0.0;
  int iterations = 0;       ///< active-set changes
  int n_active = 0;         ///< active constraints at the end, equalities included
  int infeasible_row = -1;  ///< Infeasible: the inequality row (or, n_in + i, equality i) that could not be met
};

class Solver {
 public:
  /// A solver for problems of n unknowns, n_eq equalities and n_in
  /// inequality rows. @throws std::invalid_argument on sizes as Problem's.
  Solver(int n, int n_eq, int n_in, const Settings& settings = {});

  /// Solves problem, which must have the sizes given at construction.
  /// Allocation-free. @throws std::invalid_argument on a size mismatch.
  const Solution& solve(const Problem& problem);

  const Solution& solution() const noexcept { return sol_; }
  const Settings& settings() const noexcept { return settings_; }

 private:
  /// The normal n_k and right-hand side b_k of constraint k in the form
  /// n_k^T x >= b_k (k < n_eq: equality, as n^T x = b).
  double constraint(const Problem& p, int k, Eigen::VectorXd& normal) const noexcept;
  bool add_active(int k) noexcept;
  void drop_active(int position) noexcept;
  void step_direction() noexcept;
  bool add_equalities(const Problem& p) noexcept;
  void finish(const Problem& p, Status status) noexcept;

  Settings settings_;
  int n_, n_eq_, n_in_;
  Eigen::MatrixXd H_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::MatrixXd J_;  ///< n x n, L^-T Q
  Eigen::MatrixXd R_;  ///< n x n, upper triangular in its first q columns
  Eigen::VectorXd d_, z_, r_, np_, u_, s_, row_norm_;
  Eigen::VectorXi active_;     ///< constraint ids of the active set (first q entries)
  Eigen::VectorXi is_active_;  ///< 2 n_in: 1 where a lower (2i) or upper (2i + 1) bound is active
  int q_ = 0;                  ///< size of the active set
  int q_eq_ = 0;               ///< equalities in the active set (they come first)
  Solution sol_;
};

}  // namespace dcmstress::qp
