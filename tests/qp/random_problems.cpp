#include "random_problems.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/QR>

namespace dcmstress::qp::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double uniform(std::mt19937& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
int uniform_int(std::mt19937& rng, int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); }

Eigen::VectorXd random_vector(int n, std::mt19937& rng) { return random_matrix(n, 1, rng); }

/// Bounds of row i around value c: each side open with probability 1/4.
void bounds_around(Problem& p, int i, double c, std::mt19937& rng) {
  p.lower[i] = uniform(rng, 0.0, 4.0) < 1.0 ? -kInf : c - uniform(rng, 0.0, 1.0);
  p.upper[i] = uniform(rng, 0.0, 4.0) < 1.0 ? kInf : c + uniform(rng, 0.0, 1.0);
}

Problem feasible(int n, int n_eq, int n_in, std::mt19937& rng) {
  Problem p(n, n_eq, n_in);
  p.H = random_spd(n, std::pow(10.0, uniform(rng, 0.0, 3.0)), rng);
  p.g = 3.0 * random_vector(n, rng);
  const Eigen::VectorXd x0 = random_vector(n, rng);
  p.A_eq = random_matrix(n_eq, n, rng);
  p.b_eq = p.A_eq * x0;
  p.C = random_matrix(n_in, n, rng);
  for (int i = 0; i < n_in; ++i) bounds_around(p, i, p.C.row(i).dot(x0), rng);
  return p;
}

Problem degenerate(int n, int n_in, std::mt19937& rng) {
  // x* is the optimum: g = -H x* + C_act^T lambda, lambda >= 0 with zeros,
  // with more rows through x* than unknowns and some duplicated.
  n_in = std::max(n_in, n + 1);
  Problem p(n, 0, n_in);
  p.H = random_spd(n, 10.0, rng);
  const Eigen::VectorXd x_star = random_vector(n, rng);
  p.C = random_matrix(n_in, n, rng);
  for (int i = 1; i < n_in; i += 3) p.C.row(i) = p.C.row(i - 1);  // duplicates
  Eigen::VectorXd grad = -p.H * x_star;
  for (int i = 0; i < n_in; ++i) {
    const double c = p.C.row(i).dot(x_star);
    p.upper[i] = kInf;
    p.lower[i] = c;  // active at x*
    const double lambda = uniform_int(rng, 0, 2) == 0 ? 0.0 : uniform(rng, 0.0, 1.0);
    grad += lambda * p.C.row(i).transpose();
  }
  p.g = grad;
  return p;
}

Problem rank_deficient(int n, int n_in, std::mt19937& rng) {
  const int base_eq = std::max(1, n - 2);
  Problem b = feasible(n, base_eq, n_in, rng);
  // Two more equalities: a duplicate and a combination of the first rows, both consistent.
  Problem p(n, base_eq + 2, n_in + 2);
  p.H = b.H;
  p.g = b.g;
  p.A_eq.topRows(base_eq) = b.A_eq;
  p.b_eq.head(base_eq) = b.b_eq;
  p.A_eq.row(base_eq) = b.A_eq.row(0);
  p.b_eq[base_eq] = b.b_eq[0];
  const Eigen::VectorXd w = random_vector(base_eq, rng);
  p.A_eq.row(base_eq + 1) = w.transpose() * b.A_eq;
  p.b_eq[base_eq + 1] = w.dot(b.b_eq);
  p.C.topRows(n_in) = b.C;
  p.lower.head(n_in) = b.lower;
  p.upper.head(n_in) = b.upper;
  if (n_in > 0) {  // a scaled copy of row 0, and the sum of an equality and row 0
    p.C.row(n_in) = 2.0 * b.C.row(0);
    p.lower[n_in] = 2.0 * b.lower[0];
    p.upper[n_in] = 2.0 * b.upper[0];
    p.C.row(n_in + 1) = b.C.row(0) + b.A_eq.row(0);
    p.lower[n_in + 1] = b.lower[0] + b.b_eq[0];
    p.upper[n_in + 1] = b.upper[0] + b.b_eq[0];
  } else {
    p.C.row(0) = b.A_eq.row(0);  // an inequality that repeats an equality
    p.lower[0] = b.b_eq[0] - 0.5;
    p.upper[0] = b.b_eq[0] + 0.5;
  }
  return p;
}

Problem infeasible(int n, int n_in, std::mt19937& rng) {
  Problem b = feasible(n, uniform_int(rng, 0, n - 1), std::max(n_in, 2), rng);
  switch (uniform_int(rng, 0, 3)) {
    case 0: {  // row 1 = -row 0 with bounds that exclude each other: C0 x >= 1 and C0 x <= 0.
      b.C.row(1) = -b.C.row(0);
      b.lower[0] = 1.0;
      b.upper[0] = kInf;
      b.lower[1] = 0.0;
      b.upper[1] = kInf;
      return b;
    }
    case 1: {  // an equality repeated with another right-hand side
      Problem p(n, b.n_eq() + 2, b.n_in());
      p.H = b.H;
      p.g = b.g;
      p.C = b.C;
      p.lower = b.lower;
      p.upper = b.upper;
      const Eigen::RowVectorXd a = random_matrix(1, n, rng);
      p.A_eq.topRows(b.n_eq()) = b.A_eq;
      p.b_eq.head(b.n_eq()) = b.b_eq;
      p.A_eq.row(b.n_eq()) = a;
      p.b_eq[b.n_eq()] = 1.0;
      p.A_eq.row(b.n_eq() + 1) = -3.0 * a;
      p.b_eq[b.n_eq() + 1] = -3.0 * 1.5;
      return p;
    }
    case 2: {  // an inequality row equal to an equality row, its bounds away from the equality's value
      Problem p(n, 1, b.n_in());
      p.H = b.H;
      p.g = b.g;
      p.C = b.C;
      p.lower = b.lower;
      p.upper = b.upper;
      p.A_eq.row(0) = b.C.row(0);
      p.b_eq[0] = 0.0;
      p.lower[0] = 0.5;
      p.upper[0] = 2.0;
      return p;
    }
    default: {  // the sum of rows 0 and 1 bounded below beyond what their uppers allow
      if (b.n_in() < 3) return infeasible(n, 3, rng);
      b.upper[0] = 1.0;
      b.upper[1] = 1.0;
      b.C.row(2) = b.C.row(0) + b.C.row(1);
      b.lower[2] = 2.5;
      b.upper[2] = kInf;
      return b;
    }
  }
}

Problem tight(int n, int n_in, std::mt19937& rng) {
  Problem p = feasible(n, 0, n_in, rng);
  const Eigen::VectorXd x0 = random_vector(n, rng);
  for (int i = 0; i < n_in; ++i) {
    switch (uniform_int(rng, 0, 2)) {
      case 0: p.lower[i] = p.upper[i] = p.C.row(i).dot(x0); break;  // equality as two bounds
      case 1: p.lower[i] = -kInf, p.upper[i] = kInf; break;         // open
      default: bounds_around(p, i, p.C.row(i).dot(x0), rng); break;
    }
  }
  return p;
}

}  // namespace

Eigen::MatrixXd random_matrix(int rows, int cols, std::mt19937& rng) {
  Eigen::MatrixXd M(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) M(i, j) = uniform(rng, -1.0, 1.0);
  return M;
}

std::string_view to_string(Kind kind) {
  switch (kind) {
    case Kind::Feasible: return "feasible";
    case Kind::Degenerate: return "degenerate";
    case Kind::RankDeficient: return "rank-deficient";
    case Kind::Infeasible: return "infeasible";
    case Kind::Tight: return "tight";
  }
  return "?";
}

Eigen::MatrixXd random_spd(int n, double cond, std::mt19937& rng) {
  const Eigen::MatrixXd Q = random_matrix(n, n, rng).householderQr().householderQ();
  Eigen::VectorXd eig(n);
  for (int i = 0; i < n; ++i) eig[i] = std::pow(cond, n > 1 ? double(i) / (n - 1) : 0.0);
  return Q * eig.asDiagonal() * Q.transpose();
}

Problem random_problem(Kind kind, int max_n, int max_in, std::mt19937& rng) {
  const int n = uniform_int(rng, 1, max_n);
  const int n_in = uniform_int(rng, 0, max_in);
  switch (kind) {
    case Kind::Feasible: return feasible(n, uniform_int(rng, 0, std::min(n - 1, 2)), n_in, rng);
    case Kind::Degenerate: return degenerate(n, n_in, rng);
    case Kind::RankDeficient: return rank_deficient(std::max(n, 2), n_in, rng);
    case Kind::Infeasible: return infeasible(n, n_in, rng);
    case Kind::Tight: return tight(n, n_in, rng);
  }
  return Problem(n, 0, 0);
}

}  // namespace dcmstress::qp::test
