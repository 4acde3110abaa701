// A solve allocates nothing once the solver is constructed (tests/support's
// allocation counter), on a problem of the whole-body controller's size that
// adds and drops constraints.

#include <catch2/catch.hpp>

#include <random>

#include "dcmstress/qp/solver.hpp"
#include "dcmstress/test/allocation_counter.hpp"
#include "random_problems.hpp"

using namespace dcmstress;

TEST_CASE("a solve allocates nothing", "[qp][allocation]") {
  std::mt19937 rng(3);
  qp::Problem p(45, 6, 130);
  p.H = qp::test::random_spd(45, 1e3, rng);
  p.g = 10.0 * qp::test::random_matrix(45, 1, rng);
  p.A_eq = qp::test::random_matrix(6, 45, rng);
  p.C = qp::test::random_matrix(130, 45, rng);
  p.lower.setConstant(-0.2);
  p.upper.setConstant(0.2);
  qp::Solver solver(45, 6, 130);
  int iterations = 0;
  const long allocations = test::count_allocations([&] {
    for (int k = 0; k < 5; ++k) {
      p.g[k] += 1.0;
      iterations += solver.solve(p).iterations;
    }
  });
  CHECK(solver.solution().status == qp::Status::Optimal);
  CHECK(iterations > 5 * 10);
  CHECK(allocations == 0);
}
