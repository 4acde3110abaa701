// Every control-tick call of lib/dcm, run with tests/support's allocation
// counter (every operator new and malloc) and Eigen's malloc guard: a tick
// must allocate nothing.
#define EIGEN_RUNTIME_NO_MALLOC
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <vector>

#include "dcmstress/dcm/ankle_set.hpp"
#include "dcmstress/dcm/reference_generator.hpp"
#include "dcmstress/dcm/step_adjuster.hpp"
#include "dcmstress/dcm/stumble.hpp"
#include "dcmstress/dcm/tracking.hpp"
#include "dcmstress/test/allocation_counter.hpp"
#include "example_plan.hpp"

using namespace dcmstress::dcm;

TEST_CASE("the counting operator new sees allocations") {
  const dcmstress::test::AllocationScope allocations;
  auto* p = new std::vector<int>(100);
  delete p;
  CHECK(allocations.count() >= (dcmstress::test::kAllocationCounting ? 2 : 0));
}

TEST_CASE("a whole control tick of lib/dcm allocates nothing") {
  const Timing timing = test::example_timing();
  FootstepPlan plan = test::example_plan(8);
  FootstepPlan spare(16);
  ReferenceGenerator planned(timing, 16);
  ReferenceGenerator reference(timing, 16);
  const StepAdjuster adjuster(timing, ConvexPolygon::rectangle(0.05, 0.03));
  planned.update(plan);
  const Eigen::Vector3d k_xi = Eigen::Vector3d::Constant(3.0);
  const double b = planned.coefficients().b();
  double checksum = 0.0;

  const dcmstress::test::AllocationScope scope;
  Eigen::internal::set_is_malloc_allowed(false);
  for (double t = -0.1; t < planned.duration() + 0.2; t += 0.001) {
    const Phase phase = planned.phase(t);
    const DcmReference ref_plan = planned.evaluate(phase);
    const Eigen::Vector3d xi_W = ref_plan.xi_W + Eigen::Vector3d(0.03, -0.02, 0.0);
    const StepAdjustment a = adjuster.solve(plan, phase, (xi_W - ref_plan.xi_W).head<2>());
    std::optional<VrpWaypointOverride> waypoint = push_adjusted_waypoint(a, timing.dz);
    if (waypoint && phase.support == Support::Single) {
      waypoint->v_W = stumble_adapted_vrp(waypoint->v_W, Eigen::Vector3d(0.01, 0.0, 0.0), phase.t, timing.t_ss);
    }
    const DcmReference ref = waypoint ? planned.evaluate(phase, *waypoint) : ref_plan;
    reference.update(plan, waypoint);
    const DcmReference recomputed = reference.evaluate(phase);
    const Eigen::Vector3d v_cmd = dcm_tracking_vrp(ref, xi_W, k_xi, b);
    const Eigen::Vector3d F = desired_contact_force(xi_W, v_cmd, 76.4, b);
    checksum += F.x() + a.f_step + recomputed.xi_W.x();
  }
  spare.assign(plan);
  land_footstep(plan, 3, plan[3].p_W + Eigen::Vector3d(-0.1, 0.02, 0.0));
  planned.update(plan);
  Eigen::internal::set_is_malloc_allowed(true);
  const long allocations = scope.count();

  CHECK(allocations == 0);
  CHECK(std::isfinite(checksum));
}
