#include <catch2/catch.hpp>

#include "dcmstress/dcm/footstep_plan.hpp"
#include "dcmstress/dcm/reference_generator.hpp"
#include "example_plan.hpp"

using namespace dcmstress::dcm;

TEST_CASE("a plan has a fixed capacity") {
  FootstepPlan plan(2);
  plan.push_back(Footstep{});
  plan.push_back(Footstep{});
  CHECK(plan.size() == 2);
  CHECK_THROWS_AS(plan.push_back(Footstep{}), std::length_error);

  FootstepPlan small(3);
  CHECK_THROWS_AS(small.assign(test::example_plan(4)), std::length_error);
}

TEST_CASE("a copy keeps the capacity") {
  const FootstepPlan source = test::example_plan(4, 12);
  const FootstepPlan copy = source;
  CHECK(copy.capacity() == 12);
  CHECK(copy.size() == 4);
  FootstepPlan assigned(2);
  assigned = source;
  CHECK(assigned.capacity() == 12);
  CHECK(assigned[3].p_W == source[3].p_W);
}

TEST_CASE("assign copies every footstep") {
  const FootstepPlan source = test::example_plan(6);
  FootstepPlan copy(16);
  copy.assign(source);
  REQUIRE(copy.size() == 6);
  for (std::size_t k = 0; k < 6; ++k) {
    CHECK(copy[k].p_W == source[k].p_W);
    CHECK(copy[k].yaw == source[k].yaw);
    CHECK(copy[k].side == source[k].side);
  }
}

TEST_CASE("landing a footstep moves the later ones by the same displacement") {
  const FootstepPlan planned = test::example_plan(6);
  FootstepPlan plan = planned;
  const Eigen::Vector3d p_W_touchdown = planned[3].p_W + Eigen::Vector3d(-0.12, 0.05, 0.01);
  land_footstep(plan, 3, p_W_touchdown);
  CHECK(plan[3].p_W == p_W_touchdown);
  CHECK(plan[3].yaw == planned[3].yaw);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(plan[k].p_W == planned[k].p_W);
  }
  for (std::size_t k = 4; k < 6; ++k) {
    CHECK((plan[k].p_W - planned[k].p_W).isApprox(Eigen::Vector3d(-0.12, 0.05, 0.0), 1e-15));
  }
}

TEST_CASE("yaw_rotation turns the x axis by the yaw") {
  const Eigen::Vector2d x = yaw_rotation(0.5) * Eigen::Vector2d::UnitX();
  CHECK(x.x() == Approx(std::cos(0.5)));
  CHECK(x.y() == Approx(std::sin(0.5)));
}

TEST_CASE("the touchdown policy moves the reference at touchdown by g0 gs0 (1 - a0) d") {
  const Timing timing = test::example_timing();
  FootstepPlan plan = test::example_plan(10);
  const std::size_t i = 3;
  const Eigen::Vector3d d(-0.1, 0.04, 0.0);
  ReferenceGenerator swinging(timing, 16);
  ReferenceGenerator landed(timing, 16);
  swinging.update(plan, VrpWaypointOverride{i + 1, plan[i + 1].p_W + d + Eigen::Vector3d(0, 0, timing.dz)});
  land_footstep(plan, i + 1, plan[i + 1].p_W + d);
  landed.update(plan);
  const Eigen::Vector3d jump = landed.evaluate(Phase{i, Support::Double, 0.0}).xi_W -
                               swinging.evaluate(Phase{i, Support::Single, timing.t_ss}).xi_W;
  const PhaseCoefficients c(timing);
  CHECK((jump - c.gamma_ds0() * c.gamma_ss0() * (1.0 - c.alpha_ds0()) * d).norm() < 1e-15);
}
