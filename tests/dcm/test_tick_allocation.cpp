// Every control-tick call of lib/dcm, run with a counting global operator new
// and Eigen's malloc guard: a tick must allocate nothing.
#define EIGEN_RUNTIME_NO_MALLOC
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "dcmstress/dcm/ankle_set.hpp"
#include "dcmstress/dcm/reference_generator.hpp"
#include "dcmstress/dcm/step_adjuster.hpp"
#include "dcmstress/dcm/stumble.hpp"
#include "dcmstress/dcm/tracking.hpp"
#include "example_plan.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace dcmstress::dcm;

TEST_CASE("the counting operator new sees allocations") {
  const long before = g_allocations.load();
  auto* p = new std::vector<int>(100);
  delete p;
  CHECK(g_allocations.load() - before >= 2);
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

  const long before = g_allocations.load();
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
  const long allocations = g_allocations.load() - before;

  CHECK(allocations == 0);
  CHECK(std::isfinite(checksum));
}
