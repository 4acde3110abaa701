#pragma once
/// @file
/// Test support for lib/qp: random problems of known character.

#include <random>
#include <string_view>

#include "dcmstress/qp/problem.hpp"

namespace dcmstress::qp::test {

enum class Kind {
  Feasible,       ///< random bounds around a random feasible point
  Degenerate,     ///< more bounds active at the optimum than unknowns, zero multipliers, duplicates
  RankDeficient,  ///< dependent equality rows (consistent) and inequality rows that combine others
  Infeasible,     ///< contradicting equalities, bounds or combinations of both
  Tight,          ///< rows with lower == upper, open bounds, or no inequality at all
};

std::string_view to_string(Kind kind);

/// A random problem of the kind, with n <= max_n unknowns. Infeasible
/// problems are infeasible by construction; the others feasible.
Problem random_problem(Kind kind, int max_n, int max_in, std::mt19937& rng);

/// A rows x cols matrix of entries uniform in [-1, 1].
Eigen::MatrixXd random_matrix(int rows, int cols, std::mt19937& rng);

/// A random n x n symmetric positive definite matrix of condition at most cond.
Eigen::MatrixXd random_spd(int n, double cond, std::mt19937& rng);

}  // namespace dcmstress::qp::test
