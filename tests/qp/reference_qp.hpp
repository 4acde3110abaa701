#pragma once
/// @file
/// Test support for lib/qp: an independent solver (every active set
/// enumerated, each KKT system solved by a complete orthogonal decomposition)
/// and the KKT conditions of a solution.

#include <optional>

#include <Eigen/Core>

#include "dcmstress/qp/problem.hpp"
#include "dcmstress/qp/solver.hpp"

namespace dcmstress::qp::test {

/// The minimiser by enumeration of every active set of at most n inequality
/// bounds: of the sets whose KKT point is feasible with multipliers of the
/// right sign (within tol), the one that violates least; nullopt if none
/// passes (the problem is infeasible). Small problems only (3^n_in sets).
std::optional<Eigen::VectorXd> enumerate_active_sets(const Problem& p, double tol = 1e-7);

/// The largest violations of the KKT conditions of a solution.
struct KktResiduals {
  double stationarity = 0.0;     ///< |H x + g - A_eq^T y - C^T z|_inf
  double primal = 0.0;           ///< largest equality residual or bound violation
  double dual_sign = 0.0;        ///< largest multiplier of the wrong sign for its bound
  double complementarity = 0.0;  ///< largest |z_i| times the distance to the bound its sign names
  double worst() const noexcept;
};

KktResiduals kkt_residuals(const Problem& p, const Solution& s);

}  // namespace dcmstress::qp::test
