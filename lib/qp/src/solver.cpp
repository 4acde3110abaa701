#include "dcmstress/qp/solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Jacobi>

namespace dcmstress::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Relative size below which a step direction or a new R diagonal counts as
/// zero: the constraint is (numerically) a combination of the active ones.
constexpr double kDependence = 1e-12;

/// Rotates columns a and b of M by (c, s): a' = c a + s b, b' = -s a + c b.
/// (Eigen's rotation (c, s) on the right maps them to c a - s b, s a + c b.)
void rotate_columns(Eigen::MatrixXd& M, int a, int b, double c, double s) noexcept {
  M.applyOnTheRight(a, b, Eigen::JacobiRotation<double>(c, -s));
}

}  // namespace

std::string_view to_string(Status status) noexcept {
  switch (status) {
    case Status::Optimal: return "optimal";
    case Status::Infeasible: return "infeasible";
    case Status::NotConvex: return "not convex";
    case Status::MaxIterations: return "iteration limit";
    case Status::InvalidInput: return "invalid input";
  }
  return "unknown";
}

Solver::Solver(int n, int n_eq, int n_in, const Settings& settings)
    : settings_(settings), n_(n), n_eq_(n_eq), n_in_(n_in) {
  const Problem sizes(n, n_eq, n_in);  // validates the sizes
  if (!(settings.feasibility_tolerance > 0.0) || !(settings.regularization >= 0.0) || settings.max_iterations < 0)
    throw std::invalid_argument(
        "qp::Solver: feasibility_tolerance must be > 0, regularization >= 0, max_iterations >= 0");
  if (settings_.max_iterations == 0) settings_.max_iterations = 10 * (n + n_eq + 2 * n_in);
  H_ = Eigen::MatrixXd::Zero(n, n);
  llt_ = Eigen::LLT<Eigen::MatrixXd>(n);
  J_ = Eigen::MatrixXd::Zero(n, n);
  R_ = Eigen::MatrixXd::Zero(n, n);
  d_ = z_ = r_ = np_ = u_ = Eigen::VectorXd::Zero(n);
  s_ = Eigen::VectorXd::Zero(n_in);
  row_norm_ = Eigen::VectorXd::Ones(n_in);
  active_ = Eigen::VectorXi::Zero(n);
  is_active_ = Eigen::VectorXi::Zero(2 * n_in);
  sol_.x = Eigen::VectorXd::Zero(n);
  sol_.y_eq = Eigen::VectorXd::Zero(n_eq);
  sol_.z_in = Eigen::VectorXd::Zero(n_in);
}

double Solver::constraint(const Problem& p, int k, Eigen::VectorXd& normal) const noexcept {
  if (k < n_eq_) {
    normal = p.A_eq.row(k).transpose();
    return p.b_eq[k];
  }
  const int row = (k - n_eq_) / 2;
  if ((k - n_eq_) % 2 == 0) {
    normal = p.C.row(row).transpose();
    return p.lower[row];
  }
  normal = -p.C.row(row).transpose();
  return -p.upper[row];
}

// d = J^T n, z = J_2 d_2 (the primal step), r = R^-1 d_1 (the dual step).
void Solver::step_direction() noexcept {
  d_.noalias() = J_.transpose() * np_;
  z_.noalias() = J_.rightCols(n_ - q_) * d_.tail(n_ - q_);
  r_.head(q_) = d_.head(q_);
  R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solveInPlace(r_.head(q_));
}

// Givens rotations zero d below position q, carried into J; R gains d's head
// as its new column. False if the constraint depends on the active ones.
bool Solver::add_active(int k) noexcept {
  for (int j = n_ - 1; j > q_; --j) {
    const double a = d_[j - 1], b = d_[j];
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    d_[j - 1] = h;
    d_[j] = 0.0;
    rotate_columns(J_, j - 1, j, a / h, b / h);
  }
  if (std::abs(d_[q_]) <= kDependence * d_.norm()) return false;
  R_.col(q_).head(q_ + 1) = d_.head(q_ + 1);
  active_[q_] = k;
  if (k >= n_eq_) is_active_[k - n_eq_] = 1;
  ++q_;
  return true;
}

// Removes the constraint at position l: R's later columns shift left and
// Givens rotations of rows restore its triangle, carried into J.
void Solver::drop_active(int l) noexcept {
  if (active_[l] >= n_eq_) is_active_[active_[l] - n_eq_] = 0;
  for (int j = l; j + 1 < q_; ++j) {
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
    active_[j] = active_[j + 1];
    u_[j] = u_[j + 1];
  }
  --q_;
  for (int j = l; j < q_; ++j) {
    const double a = R_(j, j), b = R_(j + 1, j);
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double c = a / h, s = b / h;
    for (int col = j; col < q_; ++col) {
      const double x = R_(j, col), y = R_(j + 1, col);
      R_(j, col) = c * x + s * y;
      R_(j + 1, col) = -s * x + c * y;
    }
    rotate_columns(J_, j, j + 1, c, s);
  }
}

bool Solver::add_equalities(const Problem& p) noexcept {
  Eigen::VectorXd& x = sol_.x;
  for (int i = 0; i < n_eq_; ++i) {
    const double b = constraint(p, i, np_);
    const double violation = np_.dot(x) - b;
    step_direction();
    const double zn = z_.dot(np_);
    if (zn <= kDependence * d_.squaredNorm()) {
      // A combination of the equalities already active: redundant or contradicting.
      const double norm = std::max(np_.norm(), std::numeric_limits<double>::min());
      if (std::abs(violation) / norm <= settings_.feasibility_tolerance) continue;
      sol_.infeasible_row = n_in_ + i;
      return false;
    }
    const double t = -violation / zn;
    x.noalias() += t * z_;
    u_.head(q_) -= t * r_.head(q_);
    u_[q_] = t;
    ++sol_.iterations;
    if (!add_active(i)) continue;  // zn > 0 makes this unreachable but for rounding
    ++q_eq_;
  }
  return true;
}

const Solution& Solver::solve(const Problem& p) {
  if (p.n() != n_ || p.n_eq() != n_eq_ || p.n_in() != n_in_ || p.H.rows() != n_ || p.H.cols() != n_ ||
      p.A_eq.rows() != n_eq_ || p.A_eq.cols() != n_ || p.C.rows() != n_in_ || p.C.cols() != n_ ||
      p.upper.size() != n_in_)
    throw std::invalid_argument("qp::Solver::solve: the problem's sizes differ from the solver's (n " +
                                std::to_string(n_) + ", n_eq " + std::to_string(n_eq_) + ", n_in " +
                                std::to_string(n_in_) + ")");
  sol_.iterations = 0;
  sol_.n_active = 0;
  sol_.infeasible_row = -1;
  sol_.objective = 0.0;
  sol_.x.setZero();
  sol_.y_eq.setZero();
  sol_.z_in.setZero();
  q_ = q_eq_ = 0;
  u_.setZero();
  is_active_.setZero();

  if (!p.H.allFinite() || !p.g.allFinite() || !p.A_eq.allFinite() || !p.b_eq.allFinite() || !p.C.allFinite() ||
      p.lower.hasNaN() || p.upper.hasNaN()) {
    sol_.status = Status::InvalidInput;
    return sol_;
  }
  for (int i = 0; i < n_in_; ++i)
    if (p.lower[i] > p.upper[i] || p.lower[i] == kInf || p.upper[i] == -kInf) {
      sol_.infeasible_row = i;
      sol_.status = Status::Infeasible;
      return sol_;
    }

  // H = L L^T; J = L^-T; the unconstrained minimum x = -H^-1 g = -J J^T g.
  H_ = p.H.selfadjointView<Eigen::Lower>();
  H_.diagonal().array() += settings_.regularization;
  llt_.compute(H_);
  if (llt_.info() != Eigen::Success) {
    sol_.status = Status::NotConvex;
    return sol_;
  }
  J_.setIdentity();
  llt_.matrixU().solveInPlace(J_);
  np_.noalias() = J_.transpose() * p.g;
  sol_.x.noalias() = -J_ * np_;
  for (int i = 0; i < n_in_; ++i) row_norm_[i] = std::max(p.C.row(i).norm(), std::numeric_limits<double>::min());

  if (!add_equalities(p)) {
    finish(p, Status::Infeasible);
    return sol_;
  }

  Eigen::VectorXd& x = sol_.x;
  const double tol = settings_.feasibility_tolerance;
  while (true) {
    // The most violated inequality, in distance units.
    s_.noalias() = p.C * x;
    int k = -1;
    double worst = -tol;
    for (int i = 0; i < n_in_; ++i) {
      const double below = (s_[i] - p.lower[i]) / row_norm_[i], above = (p.upper[i] - s_[i]) / row_norm_[i];
      if (below < worst && !is_active_[2 * i]) worst = below, k = n_eq_ + 2 * i;
      if (above < worst && !is_active_[2 * i + 1]) worst = above, k = n_eq_ + 2 * i + 1;
    }
    if (k < 0) {
      finish(p, Status::Optimal);
      return sol_;
    }

    double u_k = 0.0;  // multiplier of the constraint being added
    while (true) {
      if (sol_.iterations >= settings_.max_iterations) {
        finish(p, Status::MaxIterations);
        return sol_;
      }
      const double b = constraint(p, k, np_);
      const double violation = np_.dot(x) - b;  // < 0
      step_direction();

      // Dual (partial) step: the first active inequality whose multiplier reaches 0.
      double t1 = kInf;
      int drop = -1;
      const double r_tol = kDependence * std::max(1.0, r_.head(q_).cwiseAbs().maxCoeff());
      for (int j = q_eq_; j < q_; ++j)
        if (r_[j] > r_tol && u_[j] / r_[j] < t1) t1 = u_[j] / r_[j], drop = j;
      // Primal (full) step: the one that satisfies constraint k.
      const double zn = z_.dot(np_);
      const double t2 = zn > kDependence * d_.squaredNorm() ? -violation / zn : kInf;

      const double t = std::min(t1, t2);
      if (t == kInf) {
        sol_.infeasible_row = (k - n_eq_) / 2;
        finish(p, Status::Infeasible);
        return sol_;
      }
      if (t2 < kInf) x.noalias() += t * z_;
      u_.head(q_) -= t * r_.head(q_);
      u_k += t;
      ++sol_.iterations;
      if (t2 <= t1) {
        u_[q_] = u_k;
        add_active(k);  // false only if rounding made it look dependent: it holds now all the same
        break;
      }
      drop_active(drop);
    }
  }
}

void Solver::finish(const Problem& p, Status status) noexcept {
  sol_.status = status;
  sol_.n_active = q_;
  for (int j = 0; j < q_; ++j) {
    const int k = active_[j];
    if (k < n_eq_) {
      sol_.y_eq[k] = u_[j];
      continue;
    }
    const int row = (k - n_eq_) / 2;
    sol_.z_in[row] = (k - n_eq_) % 2 == 0 ? u_[j] : -u_[j];
  }
  np_.noalias() = H_ * sol_.x;
  sol_.objective = 0.5 * sol_.x.dot(np_) + p.g.dot(sol_.x);
}

}  // namespace dcmstress::qp
