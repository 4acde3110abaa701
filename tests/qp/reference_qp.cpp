#include "reference_qp.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/QR>

namespace dcmstress::qp::test {
namespace {

double max_violation(const Problem& p, const Eigen::VectorXd& x) {
  double v = p.n_eq() > 0 ? (p.A_eq * x - p.b_eq).cwiseAbs().maxCoeff() : 0.0;
  const Eigen::VectorXd cx = p.C * x;
  for (int i = 0; i < p.n_in(); ++i) v = std::max({v, p.lower[i] - cx[i], cx[i] - p.upper[i]});
  return v;
}

}  // namespace

double KktResiduals::worst() const noexcept { return std::max({stationarity, primal, dual_sign, complementarity}); }

std::optional<Eigen::VectorXd> enumerate_active_sets(const Problem& p, double tol) {
  const int n = p.n(), m = p.n_in();
  const Eigen::MatrixXd H = p.H.selfadjointView<Eigen::Lower>();
  std::vector<int> state(m, 0);  // 0 off, 1 lower, 2 upper
  // Of the sets that pass, the one whose point and multipliers violate least:
  // near-parallel rows let a wrong set pass within the tolerance.
  std::optional<Eigen::VectorXd> best;
  double best_error = tol;
  while (true) {
    std::vector<int> rows;
    for (int i = 0; i < m; ++i)
      if (state[i] != 0) rows.push_back(i);
    const bool usable = static_cast<int>(rows.size()) <= n && std::all_of(rows.begin(), rows.end(), [&](int i) {
                          return std::isfinite(state[i] == 1 ? p.lower[i] : p.upper[i]);
                        });
    if (usable) {
      const int k = p.n_eq() + static_cast<int>(rows.size());
      Eigen::MatrixXd A(k, n);
      Eigen::VectorXd b(k);
      A.topRows(p.n_eq()) = p.A_eq;
      b.head(p.n_eq()) = p.b_eq;
      for (std::size_t j = 0; j < rows.size(); ++j) {
        const int i = rows[j];
        A.row(p.n_eq() + j) = p.C.row(i);
        b[p.n_eq() + j] = state[i] == 1 ? p.lower[i] : p.upper[i];
      }
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + k, n + k);
      K.topLeftCorner(n, n) = H;
      K.topRightCorner(n, k) = -A.transpose();
      K.bottomLeftCorner(k, n) = A;
      Eigen::VectorXd rhs(n + k);
      rhs << -p.g, b;
      const Eigen::VectorXd sol = K.completeOrthogonalDecomposition().solve(rhs);
      const double scale = 1.0 + rhs.cwiseAbs().maxCoeff();
      const Eigen::VectorXd x = sol.head(n);
      double error = std::max((K * sol - rhs).cwiseAbs().maxCoeff(), max_violation(p, x));
      for (std::size_t j = 0; j < rows.size(); ++j) {
        const double lambda = sol[n + p.n_eq() + j];
        error = std::max(error, state[rows[j]] == 1 ? -lambda : lambda);
      }
      error /= scale;
      if (error <= best_error) best = x, best_error = error;
    }
    int i = 0;
    while (i < m && state[i] == 2) state[i++] = 0;
    if (i == m) return best;
    ++state[i];
  }
}

KktResiduals kkt_residuals(const Problem& p, const Solution& s) {
  KktResiduals r;
  const Eigen::MatrixXd H = p.H.selfadjointView<Eigen::Lower>();
  r.stationarity = (H * s.x + p.g - p.A_eq.transpose() * s.y_eq - p.C.transpose() * s.z_in).cwiseAbs().maxCoeff();
  r.primal = max_violation(p, s.x);
  const Eigen::VectorXd cx = p.C * s.x;
  for (int i = 0; i < p.n_in(); ++i) {
    const double z = s.z_in[i];
    if (z > 0.0) {
      r.dual_sign = std::max(r.dual_sign, std::isfinite(p.lower[i]) ? 0.0 : z);
      if (std::isfinite(p.lower[i])) r.complementarity = std::max(r.complementarity, z * std::abs(cx[i] - p.lower[i]));
    } else if (z < 0.0) {
      r.dual_sign = std::max(r.dual_sign, std::isfinite(p.upper[i]) ? 0.0 : -z);
      if (std::isfinite(p.upper[i])) r.complementarity = std::max(r.complementarity, -z * std::abs(cx[i] - p.upper[i]));
    }
  }
  return r;
}

}  // namespace dcmstress::qp::test
