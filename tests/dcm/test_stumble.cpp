#include <catch2/catch.hpp>

#include "dcmstress/dcm/reference_generator.hpp"
#include "dcmstress/dcm/stumble.hpp"
#include "example_plan.hpp"

using namespace dcmstress::dcm;

TEST_CASE("the stumble-adapted VRP at t = T_SS equals the jump version (eq. 27)") {
  const double t_ss = 0.6;
  const Eigen::Vector3d p_W_push(0.45, 0.1, 0.02);
  const Eigen::Vector3d v_W_push = p_W_push + Eigen::Vector3d(0, 0, 0.85);
  const Eigen::Vector3d p_W_touchdown = p_W_push + Eigen::Vector3d(0.1, -0.03, 0.015);
  const Eigen::Vector3d r_W_err = p_W_touchdown - p_W_push;
  const Eigen::Vector3d jump = touchdown_adapted_vrp(v_W_push, p_W_touchdown, p_W_push);
  CHECK((stumble_adapted_vrp(v_W_push, r_W_err, t_ss, t_ss) - jump).norm() < 1e-16);
  CHECK(jump.z() == v_W_push.z());
  CHECK(stumble_adapted_vrp(v_W_push, r_W_err, 0.0, t_ss) == v_W_push);
  CHECK((stumble_adapted_vrp(v_W_push, r_W_err, 0.3, t_ss) - v_W_push).isApprox(0.5 * Eigen::Vector3d(0.1, -0.03, 0)));
}

TEST_CASE("with the adapted waypoint the reference is continuous at touchdown") {
  const Timing timing = test::example_timing();
  const FootstepPlan plan = test::example_plan(8);
  const std::size_t i = 3;
  const Eigen::Vector3d dz(0, 0, timing.dz);
  const Eigen::Vector3d p_W_touchdown = plan[i + 1].p_W + Eigen::Vector3d(0.1, 0.0, 0.0);

  ReferenceGenerator swinging(timing, 16);
  const Eigen::Vector3d r_W_err = p_W_touchdown - plan[i + 1].p_W;
  swinging.update(plan, VrpWaypointOverride{i + 1, stumble_adapted_vrp(plan[i + 1].p_W + dz, r_W_err, timing.t_ss,
                                                                       timing.t_ss)});
  const Eigen::Vector3d xi_before = swinging.evaluate(Phase{i, Support::Single, timing.t_ss}).xi_W;

  FootstepPlan landed = plan;
  Footstep f = landed[i + 1];
  f.p_W = p_W_touchdown;
  landed.replace(i + 1, f);
  ReferenceGenerator after(timing, 16);
  after.update(landed);
  const Eigen::Vector3d xi_after = after.evaluate(Phase{i, Support::Double, 0.0}).xi_W;
  CHECK((xi_before - xi_after).norm() < 1e-15);

  // Without the adaptation the reference jumps at touchdown.
  ReferenceGenerator unadapted(timing, 16);
  unadapted.update(plan);
  CHECK((unadapted.evaluate(Phase{i, Support::Single, timing.t_ss}).xi_W - xi_after).norm() > 1e-2);
}
