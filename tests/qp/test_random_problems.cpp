// The solver on 1,000 random problems of five kinds (feasible, degenerate,
// rank-deficient, infeasible, tight) against an independent solver that
// enumerates every active set, and against the KKT conditions; then 100
// problems of the QP whole-body controller's size against the KKT conditions.

#include <catch2/catch.hpp>

#include <array>
#include <random>

#include "random_problems.hpp"
#include "reference_qp.hpp"

using namespace dcmstress;
using qp::test::Kind;

TEST_CASE("1,000 random problems agree with active-set enumeration and meet the KKT conditions", "[qp]") {
  std::mt19937 rng(20261225);
  const std::array kinds{Kind::Feasible, Kind::Degenerate, Kind::RankDeficient, Kind::Infeasible, Kind::Tight};
  std::array<int, 5> optimal{}, infeasible{};
  for (int trial = 0; trial < 1000; ++trial) {
    const Kind kind = kinds[trial % kinds.size()];
    const qp::Problem p = qp::test::random_problem(kind, 6, 5, rng);
    qp::Solver solver(p.n(), p.n_eq(), p.n_in());
    const qp::Solution& s = solver.solve(p);
    const auto reference = qp::test::enumerate_active_sets(p);
    INFO("trial " << trial << " (" << qp::test::to_string(kind) << "), n " << p.n() << ", n_eq " << p.n_eq()
                  << ", n_in " << p.n_in() << ": " << qp::to_string(s.status));
    if (kind == Kind::Infeasible) {
      REQUIRE_FALSE(reference);
      REQUIRE(s.status == qp::Status::Infeasible);
      ++infeasible[trial % kinds.size()];
      continue;
    }
    REQUIRE(reference);
    REQUIRE(s.status == qp::Status::Optimal);
    const double scale = 1.0 + reference->cwiseAbs().maxCoeff();
    CHECK((s.x - *reference).cwiseAbs().maxCoeff() <= 1e-6 * scale);
    const qp::test::KktResiduals r = qp::test::kkt_residuals(p, s);
    CHECK(r.stationarity <= 1e-8 * (1.0 + p.g.cwiseAbs().maxCoeff()));
    CHECK(r.primal <= 1e-8 * scale);
    CHECK(r.dual_sign == 0.0);
    CHECK(r.complementarity <= 1e-8 * scale);
    ++optimal[trial % kinds.size()];
  }
  CHECK(optimal[0] == 200);
  CHECK(infeasible[3] == 200);
}

TEST_CASE("problems of the whole-body controller's size meet the KKT conditions", "[qp]") {
  // 45 unknowns, 6 equalities, 130 two-sided rows, bounds around a feasible
  // point: too large to enumerate, so the KKT conditions are the certificate.
  std::mt19937 rng(7);
  int active_sum = 0;
  for (int trial = 0; trial < 100; ++trial) {
    qp::Problem p(45, 6, 130);
    p.H = qp::test::random_spd(45, 1e4, rng);
    p.g = 10.0 * qp::test::random_matrix(45, 1, rng);
    const Eigen::VectorXd x0 = qp::test::random_matrix(45, 1, rng);
    p.A_eq = qp::test::random_matrix(6, 45, rng);
    p.b_eq = p.A_eq * x0;
    p.C = qp::test::random_matrix(130, 45, rng);
    const Eigen::VectorXd c0 = p.C * x0;
    p.lower = c0.array() - 0.1;
    p.upper = c0.array() + 0.1;
    qp::Solver solver(45, 6, 130);
    const qp::Solution& s = solver.solve(p);
    INFO("trial " << trial << ": " << qp::to_string(s.status) << " after " << s.iterations << " iterations");
    REQUIRE(s.status == qp::Status::Optimal);
    const qp::test::KktResiduals r = qp::test::kkt_residuals(p, s);
    CHECK(r.stationarity <= 1e-7 * (1.0 + p.g.cwiseAbs().maxCoeff()));
    CHECK(r.primal <= 1e-8);
    CHECK(r.dual_sign == 0.0);
    CHECK(r.complementarity <= 1e-7);
    active_sum += s.n_active;
  }
  CHECK(active_sum > 100 * 10);  // the bounds do bind: the test is not the unconstrained case
}
