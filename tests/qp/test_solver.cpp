// lib/qp's solver on problems with known answers: closed forms, each status,
// the multipliers' signs, the regularisation, and its input checks.

#include <catch2/catch.hpp>

#include <limits>
#include <stdexcept>

#include <Eigen/LU>

#include "dcmstress/qp/solver.hpp"
#include "reference_qp.hpp"

using namespace dcmstress;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// min 1/2 |x - target|^2 on n unknowns, with n_in rows.
qp::Problem projection(const Eigen::VectorXd& target, int n_eq, int n_in) {
  qp::Problem p(static_cast<int>(target.size()), n_eq, n_in);
  p.H.setIdentity();
  p.g = -target;
  return p;
}

}  // namespace

TEST_CASE("no constraint: the unconstrained minimum -H^-1 g", "[qp]") {
  qp::Problem p(2, 0, 0);
  p.H << 4, 1, 1, 3;
  p.g << 1, 2;
  qp::Solver solver(2, 0, 0);
  const qp::Solution& s = solver.solve(p);
  REQUIRE(s.status == qp::Status::Optimal);
  const Eigen::Vector2d expected = -p.H.inverse() * p.g;
  CHECK((s.x - expected).norm() < 1e-14);
  CHECK_THAT(s.objective, WithinAbs(0.5 * expected.dot(p.H * expected) + p.g.dot(expected), 1e-14));
  CHECK(s.n_active == 0);
}

TEST_CASE("the projection onto a box clamps each coordinate, with multipliers of the bound's sign", "[qp]") {
  qp::Problem p = projection(Eigen::Vector3d(2.0, -3.0, 0.25), 0, 3);
  p.C.setIdentity();
  p.lower.setConstant(-1.0);
  p.upper.setConstant(1.0);
  qp::Solver solver(3, 0, 3);
  const qp::Solution& s = solver.solve(p);
  REQUIRE(s.status == qp::Status::Optimal);
  CHECK((s.x - Eigen::Vector3d(1.0, -1.0, 0.25)).norm() < 1e-14);
  // H x + g = C^T z: z = x - target.
  CHECK_THAT(s.z_in[0], WithinAbs(-1.0, 1e-14));  // upper bound: negative
  CHECK_THAT(s.z_in[1], WithinAbs(2.0, 1e-14));   // lower bound: positive
  CHECK_THAT(s.z_in[2], WithinAbs(0.0, 1e-14));
  CHECK(s.n_active == 2);
}

TEST_CASE("an equality: the projection onto a hyperplane", "[qp]") {
  // min 1/2 |x|^2 s.t. a^T x = b: x = a b / |a|^2, y = b / |a|^2.
  const Eigen::Vector3d a(1.0, 2.0, 2.0);
  qp::Problem p = projection(Eigen::Vector3d::Zero(), 1, 0);
  p.A_eq.row(0) = a.transpose();
  p.b_eq[0] = 3.0;
  qp::Solver solver(3, 1, 0);
  const qp::Solution& s = solver.solve(p);
  REQUIRE(s.status == qp::Status::Optimal);
  CHECK((s.x - a * 3.0 / 9.0).norm() < 1e-14);
  CHECK_THAT(s.y_eq[0], WithinAbs(3.0 / 9.0, 1e-14));
}

TEST_CASE("a constraint that has to be dropped again (the dual step)", "[qp]") {
  // min 1/2 |x - (2, 2)|^2 s.t. x0 + x1 <= 3 and x0 <= 1.2: x0 <= 1.2 binds
  // first-most-violated? The optimum is (1.2, 1.8) with only... both rows
  // checked by the KKT conditions and by enumeration, whatever order the
  // method adds them in; then with x1 <= 0.5 added, the first row is dropped.
  qp::Problem p = projection(Eigen::Vector2d(2.0, 2.0), 0, 3);
  p.C << 1, 1, 1, 0, 0, 1;
  p.upper << 3.0, 1.2, kInf;
  qp::Solver solver(2, 0, 3);
  const qp::Solution& s1 = solver.solve(p);
  REQUIRE(s1.status == qp::Status::Optimal);
  CHECK((s1.x - Eigen::Vector2d(1.2, 1.8)).norm() < 1e-12);
  CHECK(qp::test::kkt_residuals(p, s1).worst() < 1e-12);
  p.upper[2] = 0.5;
  const qp::Solution& s2 = solver.solve(p);
  REQUIRE(s2.status == qp::Status::Optimal);
  CHECK((s2.x - Eigen::Vector2d(1.2, 0.5)).norm() < 1e-12);
  CHECK(s2.z_in[0] == 0.0);  // x0 + x1 = 1.7 < 3: inactive
  CHECK(qp::test::kkt_residuals(p, s2).worst() < 1e-12);
}

TEST_CASE("infeasible problems say so and name the row", "[qp]") {
  SECTION("a lower bound above its upper bound") {
    qp::Problem p = projection(Eigen::Vector2d::Zero(), 0, 2);
    p.C.setIdentity();
    p.lower << 0.0, 1.0;
    p.upper << 1.0, 0.5;
    qp::Solver solver(2, 0, 2);
    const qp::Solution& s = solver.solve(p);
    CHECK(s.status == qp::Status::Infeasible);
    CHECK(s.infeasible_row == 1);
  }
  SECTION("two rows that exclude each other") {
    qp::Problem p = projection(Eigen::Vector2d::Zero(), 0, 2);
    p.C << 1, 1, 1, 1;
    p.lower << 1.0, -kInf;
    p.upper << kInf, 0.0;
    qp::Solver solver(2, 0, 2);
    const qp::Solution& s = solver.solve(p);
    CHECK(s.status == qp::Status::Infeasible);
    CHECK((s.infeasible_row == 0 || s.infeasible_row == 1));
  }
  SECTION("contradicting equalities: the second is named as n_in + 1") {
    qp::Problem p = projection(Eigen::Vector2d::Zero(), 2, 1);
    p.A_eq << 1, 2, 2, 4;
    p.b_eq << 1.0, 3.0;
    qp::Solver solver(2, 2, 1);
    const qp::Solution& s = solver.solve(p);
    CHECK(s.status == qp::Status::Infeasible);
    CHECK(s.infeasible_row == 1 + 1);
  }
  SECTION("a bound of +infinity below") {
    qp::Problem p = projection(Eigen::Vector2d::Zero(), 0, 1);
    p.C << 1, 0;
    p.lower << kInf;
    qp::Solver solver(2, 0, 1);
    CHECK(solver.solve(p).status == qp::Status::Infeasible);
  }
}

TEST_CASE("dependent but consistent equalities are redundant, not infeasible", "[qp]") {
  qp::Problem p = projection(Eigen::Vector2d(1.0, 1.0), 3, 0);
  p.A_eq << 1, 2, 2, 4, -1, -2;
  p.b_eq << 1.0, 2.0, -1.0;
  qp::Solver solver(2, 3, 0);
  const qp::Solution& s = solver.solve(p);
  REQUIRE(s.status == qp::Status::Optimal);
  CHECK(std::abs(s.x[0] + 2.0 * s.x[1] - 1.0) < 1e-14);
  CHECK(qp::test::kkt_residuals(p, s).worst() < 1e-13);
}

TEST_CASE("a Hessian that is not positive definite", "[qp]") {
  qp::Problem p(2, 0, 1);
  p.H << 1, 0, 0, 0;  // positive semidefinite
  p.g << 0, -1;
  p.C << 0, 1;
  p.upper << 2.0;
  SECTION("is refused without regularisation") {
    qp::Solver solver(2, 0, 1);
    CHECK(solver.solve(p).status == qp::Status::NotConvex);
  }
  SECTION("is solved with it, up to the regularisation's bias") {
    qp::Settings settings;
    settings.regularization = 1e-9;
    qp::Solver solver(2, 0, 1, settings);
    const qp::Solution& s = solver.solve(p);
    REQUIRE(s.status == qp::Status::Optimal);
    CHECK((s.x - Eigen::Vector2d(0.0, 2.0)).norm() < 1e-8);
  }
  SECTION("an indefinite one is refused") {
    p.H << 1, 0, 0, -1;
    qp::Solver solver(2, 0, 1);
    CHECK(solver.solve(p).status == qp::Status::NotConvex);
  }
}

TEST_CASE("non-finite data is invalid input; a NaN bound too, an infinite one is open", "[qp]") {
  qp::Problem p = projection(Eigen::Vector2d(1.0, 1.0), 0, 1);
  p.C << 1, 0;
  qp::Solver solver(2, 0, 1);
  CHECK(solver.solve(p).status == qp::Status::Optimal);
  p.g[1] = std::numeric_limits<double>::quiet_NaN();
  CHECK(solver.solve(p).status == qp::Status::InvalidInput);
  p.g[1] = -1.0;
  p.upper[0] = std::numeric_limits<double>::quiet_NaN();
  CHECK(solver.solve(p).status == qp::Status::InvalidInput);
  p.upper[0] = kInf;
  p.C(0, 1) = kInf;
  CHECK(solver.solve(p).status == qp::Status::InvalidInput);
}

TEST_CASE("the iteration limit stops the method with its last iterate", "[qp]") {
  qp::Problem p = projection(Eigen::Vector3d(2.0, 2.0, 2.0), 0, 3);
  p.C.setIdentity();
  p.upper.setConstant(1.0);
  qp::Settings settings;
  settings.max_iterations = 2;
  qp::Solver solver(3, 0, 3, settings);
  const qp::Solution& s = solver.solve(p);
  CHECK(s.status == qp::Status::MaxIterations);
  CHECK(s.iterations == 2);
  CHECK(s.n_active == 2);
  // The iterate is optimal for the two bounds it holds.
  CHECK((s.x.array() <= 2.0 + 1e-14).all());
  CHECK(s.x.sum() == Approx(4.0));
}

TEST_CASE("sizes are checked", "[qp]") {
  CHECK_THROWS_AS(qp::Problem(0, 0, 0), std::invalid_argument);
  CHECK_THROWS_AS(qp::Solver(2, -1, 0), std::invalid_argument);
  qp::Solver solver(2, 0, 1);
  CHECK_THROWS_AS(solver.solve(qp::Problem(2, 0, 2)), std::invalid_argument);
  qp::Settings bad;
  bad.feasibility_tolerance = 0.0;
  CHECK_THROWS_AS(qp::Solver(2, 0, 0, bad), std::invalid_argument);
}

TEST_CASE("every status has a name", "[qp]") {
  CHECK(qp::to_string(qp::Status::Optimal) == "optimal");
  CHECK(qp::to_string(qp::Status::Infeasible) == "infeasible");
  CHECK(qp::to_string(qp::Status::NotConvex) == "not convex");
  CHECK(qp::to_string(qp::Status::MaxIterations) == "iteration limit");
  CHECK(qp::to_string(qp::Status::InvalidInput) == "invalid input");
}
