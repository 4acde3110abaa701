#include <catch2/catch.hpp>

#include <cmath>

#include "dcmstress/dcm/reference_generator.hpp"
#include "example_plan.hpp"

using namespace dcmstress::dcm;

namespace {

/// xi at every multiple of dt over [0, T], by RK4 on xi_dot = (xi - v(t)) / b run
/// backwards in time (the stable direction) from the rest point, with v(t) taken
/// from the generator (v is continuous and piecewise linear, with its kinks on
/// multiples of dt).
std::vector<Eigen::Vector3d> integrate_backwards(const ReferenceGenerator& gen, double dt, std::size_t steps) {
  const double b = gen.coefficients().b();
  const auto v = [&](double t) { return gen.evaluate(t).v_W; };
  std::vector<Eigen::Vector3d> xi(steps + 1);
  xi[steps] = gen.waypoint(gen.footstep_count() - 1);
  for (std::size_t k = steps; k > 0; --k) {
    const double t = dt * static_cast<double>(k);
    const auto f = [&](double s, const Eigen::Vector3d& x) -> Eigen::Vector3d { return (x - v(s)) / b; };
    const Eigen::Vector3d& x = xi[k];
    const Eigen::Vector3d k1 = f(t, x);
    const Eigen::Vector3d k2 = f(t - dt / 2, x - dt / 2 * k1);
    const Eigen::Vector3d k3 = f(t - dt / 2, x - dt / 2 * k2);
    const Eigen::Vector3d k4 = f(t - dt, x - dt * k3);
    xi[k - 1] = x - dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return xi;
}

}  // namespace

TEST_CASE("the closed-form DCM agrees with an RK4 integration of xi_dot = (xi - v) / b") {
  for (const Timing timing : {test::example_timing(), Timing{0.5, 0.1, 0.88}}) {
    const FootstepPlan plan = test::example_plan(7);
    ReferenceGenerator gen(timing, 16);
    gen.update(plan);
    const double dt = 1e-4;
    const auto steps = static_cast<std::size_t>(std::lround(gen.duration() / dt));
    REQUIRE(std::abs(steps * dt - gen.duration()) < 1e-12);
    const auto xi = integrate_backwards(gen, dt, steps);
    double worst = 0.0;
    for (std::size_t k = 0; k <= steps; ++k) {
      worst = std::max(worst, (gen.evaluate(dt * static_cast<double>(k)).xi_W - xi[k]).norm());
    }
    CHECK(worst < 1e-9);
  }
}

TEST_CASE("xi and v are continuous at every phase boundary, and xidot = (xi - v) / b") {
  const Timing timing = test::example_timing();
  const FootstepPlan plan = test::example_plan(8);
  ReferenceGenerator gen(timing, 16);
  gen.update(plan);
  const std::size_t n = plan.size();
  for (std::size_t i = 0; i + 2 <= n; ++i) {
    if (i >= 1) {
      const DcmReference ss_end = gen.evaluate(Phase{i, Support::Single, timing.t_ss});
      const DcmReference ds_start = gen.evaluate(Phase{i, Support::Double, 0.0});
      CHECK((ss_end.xi_W - ds_start.xi_W).norm() < 1e-14);
      CHECK((gen.evaluate(Phase{i, Support::Single, 0.0}).xi_W - gen.xi_ss0(i)).norm() < 1e-15);
      CHECK((ds_start.xi_W - gen.xi_ds0(i)).norm() < 1e-15);
      CHECK((ss_end.v_W - ds_start.v_W).norm() < 1e-14);
    }
    const DcmReference ds_end = gen.evaluate(Phase{i, Support::Double, timing.t_ds});
    const DcmReference next = i + 2 < n ? gen.evaluate(Phase{i + 1, Support::Single, 0.0})
                                        : gen.evaluate(Phase{i, Support::Double, timing.t_ds + 1.0});
    CHECK((ds_end.xi_W - next.xi_W).norm() < 1e-14);
    CHECK((ds_end.v_W - next.v_W).norm() < 1e-14);
  }
  const DcmReference before = gen.evaluate(-1e-12);
  const DcmReference start = gen.evaluate(0.0);
  CHECK((before.xi_W - start.xi_W).norm() < 1e-12);

  for (double t = -0.5; t < gen.duration() + 0.5; t += 0.0137) {
    const DcmReference r = gen.evaluate(t);
    CHECK((r.xidot_W - (r.xi_W - r.v_W) / gen.coefficients().b()).norm() < 1e-12);
  }
}

TEST_CASE("the walk starts at the midpoint of both feet and rests at the midpoint of the last two") {
  const Timing timing = test::example_timing();
  const FootstepPlan plan = test::example_plan(6);
  ReferenceGenerator gen(timing, 16);
  gen.update(plan);
  const Eigen::Vector3d dz(0.0, 0.0, timing.dz);
  const Eigen::Vector3d w_start = 0.5 * (plan[0].p_W + plan[1].p_W) + dz;
  const Eigen::Vector3d w_end = 0.5 * (plan[4].p_W + plan[5].p_W) + dz;

  CHECK((gen.evaluate(0.0).v_W - w_start).norm() < 1e-15);
  CHECK((gen.evaluate(timing.t_ds).v_W - (plan[1].p_W + dz)).norm() < 1e-15);
  CHECK((gen.evaluate(-8.0).xi_W - w_start).norm() < 1e-10);
  const DcmReference rest = gen.evaluate(gen.duration() + 2.0);
  CHECK((rest.xi_W - w_end).norm() < 1e-15);
  CHECK((rest.v_W - w_end).norm() < 1e-15);
  CHECK(rest.xidot_W.norm() < 1e-15);
  // The DCM reaches the rest point exactly at the end of the final DS.
  CHECK((gen.evaluate(gen.duration()).xi_W - w_end).norm() < 1e-14);
}

TEST_CASE("a VRP waypoint override equals moving the footstep") {
  const Timing timing = test::example_timing();
  const FootstepPlan plan = test::example_plan(6);
  const Eigen::Vector3d shift(0.07, -0.04, 0.0);
  for (std::size_t k : {0u, 1u, 2u, 3u, 4u, 5u}) {
    FootstepPlan moved = plan;
    Footstep f = moved[k];
    f.p_W += shift;
    moved.replace(k, f);
    const VrpWaypointOverride waypoint{k, plan[k].p_W + shift + Eigen::Vector3d(0, 0, timing.dz)};
    ReferenceGenerator a(timing, 16);
    ReferenceGenerator b(timing, 16);
    ReferenceGenerator planned(timing, 16);
    a.update(plan, waypoint);
    b.update(moved);
    planned.update(plan);
    CHECK(a.footstep_vrp(k) == waypoint.v_W);
    CHECK(planned.footstep_vrp(k) == plan[k].p_W + Eigen::Vector3d(0, 0, timing.dz));
    for (double t = -0.3; t < a.duration() + 0.3; t += 0.01) {
      const Phase phase = planned.phase(t);
      const DcmReference from_moved = b.evaluate(phase);
      CHECK((a.evaluate(phase).xi_W - from_moved.xi_W).norm() < 1e-15);
      // The O(1) per-tick path, by linearity.
      const DcmReference shifted = planned.evaluate(phase, waypoint);
      CHECK((shifted.xi_W - from_moved.xi_W).norm() < 1e-14);
      CHECK((shifted.v_W - from_moved.v_W).norm() < 1e-14);
      CHECK((shifted.xidot_W - from_moved.xidot_W).norm() < 1e-13);
    }
  }
}

TEST_CASE("the generator rejects plans it has no room for") {
  ReferenceGenerator gen(test::example_timing(), 5);
  CHECK_THROWS_AS(gen.update(test::example_plan(6)), std::length_error);
  CHECK_THROWS_AS(gen.update(test::example_plan(2)), std::length_error);
  CHECK_THROWS_AS(ReferenceGenerator(test::example_timing(), 2), std::invalid_argument);
}
