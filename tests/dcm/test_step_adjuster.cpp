#include <catch2/catch.hpp>

#include "dcmstress/dcm/ankle_set.hpp"
#include "dcmstress/dcm/reference_generator.hpp"
#include "dcmstress/dcm/step_adjuster.hpp"
#include "example_plan.hpp"

using namespace dcmstress::dcm;

namespace {

StepAdjuster paper_adjuster() {
  return StepAdjuster(test::example_timing(), ConvexPolygon::rectangle(0.05, 0.03), StepLimits{});
}

}  // namespace

TEST_CASE("no DCM error, no adjustment") {
  const StepAdjuster adjuster = paper_adjuster();
  const FootstepPlan plan = test::example_plan(8);
  const StepAdjustment a = adjuster.solve(plan, Phase{2, Support::Single, 0.3}, Eigen::Vector2d::Zero());
  CHECK(a.xi_ankle == Eigen::Vector2d::Zero());
  CHECK(a.xi_step == Eigen::Vector2d::Zero());
  CHECK(a.dp == Eigen::Vector2d::Zero());
  REQUIRE(a.adjusted_footstep == std::optional<std::size_t>(3));
  CHECK(a.p_W_adjusted == plan[3].p_W);
  CHECK_FALSE(a.clamped);
}

TEST_CASE("an error the ankle can correct moves no footstep") {
  const StepAdjuster adjuster = paper_adjuster();
  const FootstepPlan plan = test::example_plan(8);
  const Phase phase{3, Support::Double, 0.05};
  const ConvexPolygon set = ankle_set(adjuster.coefficients(), plan, phase, adjuster.virtual_foot());
  const Eigen::Vector2d xi_err = 0.9 * set.vertex(1);
  const StepAdjustment a = adjuster.solve(plan, phase, xi_err);
  CHECK(a.xi_ankle == xi_err);
  CHECK(a.dp.norm() == 0.0);
  CHECK(a.adjusted_footstep == std::optional<std::size_t>(5));
}

TEST_CASE("the reference from the adjusted footstep leaves exactly xi_ankle to the ankle") {
  const Timing timing = test::example_timing();
  const StepAdjuster adjuster = paper_adjuster();
  const FootstepPlan plan = test::example_plan(8);
  ReferenceGenerator planned(timing, 16);
  ReferenceGenerator pushed(timing, 16);
  planned.update(plan);
  for (const Phase phase : {Phase{2, Support::Single, 0.27}, Phase{2, Support::Double, 0.12},
                            Phase{0, Support::Double, 0.1}, Phase{5, Support::Single, 0.5}}) {
    // 2 mm behind the ankle set: a backward push the next step absorbs within the limits.
    const ConvexPolygon set = ankle_set(adjuster.coefficients(), plan, phase, adjuster.virtual_foot());
    double min_x = 0.0;
    for (std::size_t j = 0; j < set.size(); ++j) {
      min_x = std::min(min_x, set.vertex(j).x());
    }
    const Eigen::Vector2d xi_err(min_x - 0.002, 0.0);
    const StepAdjustment a = adjuster.solve(plan, phase, xi_err);
    REQUIRE(a.adjusted_footstep.has_value());
    REQUIRE_FALSE(a.clamped);
    CHECK(a.xi_step.norm() > 1e-3);
    CHECK((a.f_step > 0.0 && a.f_step < 1.0));
    CHECK((a.xi_ankle + a.xi_step - xi_err).norm() < 1e-16);
    const auto waypoint = push_adjusted_waypoint(a, timing.dz);
    pushed.update(plan, waypoint);
    const Eigen::Vector2d shift = (pushed.evaluate(phase).xi_W - planned.evaluate(phase).xi_W).head<2>();
    CHECK((planned.evaluate(phase, *waypoint).xi_W - pushed.evaluate(phase).xi_W).norm() < 1e-14);
    CHECK((shift - a.xi_step).norm() < 1e-14);
    CHECK((xi_err - shift - a.xi_ankle).norm() < 1e-14);
  }
}

TEST_CASE("a large push is clamped to the step limits") {
  const StepAdjuster adjuster = paper_adjuster();
  const FootstepPlan plan = test::example_plan(8);
  // Footstep 3 is a left foot landing while the right foot 2 stands: push it to the right, hard.
  const StepAdjustment a = adjuster.solve(plan, Phase{2, Support::Single, 0.1}, Eigen::Vector2d(0.0, -0.2));
  REQUIRE(a.adjusted_footstep == std::optional<std::size_t>(3));
  CHECK(a.clamped);
  const Eigen::Vector2d d = yaw_rotation(plan[2].yaw).transpose() * (a.p_W_adjusted - plan[2].p_W).head<2>();
  CHECK(d.y() == Approx(adjuster.limits().min_foot_distance));
  CHECK(a.p_W_adjusted.z() == plan[3].p_W.z());
}

TEST_CASE("nothing is adjustable in the final double support") {
  const StepAdjuster adjuster = paper_adjuster();
  const FootstepPlan plan = test::example_plan(5);
  const StepAdjustment a = adjuster.solve(plan, Phase{3, Support::Double, 0.1}, Eigen::Vector2d(0.3, 0.0));
  CHECK_FALSE(a.adjusted_footstep.has_value());
  CHECK(a.xi_step.norm() > 0.2);
  CHECK(a.dp == Eigen::Vector2d::Zero());
  CHECK_FALSE(push_adjusted_waypoint(a, 0.85).has_value());
}

TEST_CASE("the adjuster rejects a virtual foot it cannot sum") {
  const std::vector<Eigen::Vector2d> segment{{0.0, 0.0}, {0.1, 0.0}};
  CHECK_THROWS_AS(StepAdjuster(test::example_timing(), ConvexPolygon::from_vertices(segment)), std::invalid_argument);
}
