// One full reference update per 1 kHz control tick, as the controller runs it:
// planned reference, push recovery solve, reference from the adjusted
// footstep with the stumble-adapted VRP waypoint (eq. (28)), and the DCM
// tracking law (eq. (10)) with the desired contact force. The paper's whole
// reference generation took 45 us; the target here is 2 us.
// Two variants of the adjusted reference: the O(1) linear shift
// (ReferenceGenerator::evaluate(phase, waypoint)) and the full backward
// recursion over all footsteps (update(plan, waypoint) + evaluate(phase)).
#include <benchmark/benchmark.h>

#include "bench_dcm_walk.hpp"
#include "dcmstress/dcm/reference_generator.hpp"
#include "dcmstress/dcm/step_adjuster.hpp"
#include "dcmstress/dcm/stumble.hpp"
#include "dcmstress/dcm/tracking.hpp"

namespace {

using namespace dcmstress::dcm;

void run(benchmark::State& state, bool full_recursion) {
  const Timing timing{0.6, 0.2, 0.85};
  const auto n = static_cast<std::size_t>(state.range(0));
  const FootstepPlan plan = dcmstress::bench::straight_walk(n);
  ReferenceGenerator planned(timing, n);
  ReferenceGenerator reference(timing, n);
  planned.update(plan);
  const StepAdjuster adjuster(timing, ConvexPolygon::rectangle(0.05, 0.03));
  const Eigen::Vector3d k_xi = Eigen::Vector3d::Constant(3.0);
  const Eigen::Vector3d r_W_err(0.02, -0.01, 0.0);
  const double b = planned.coefficients().b();
  const double duration = planned.duration();
  double t = 0.0;
  for (auto _ : state) {
    const Phase phase = planned.phase(t);
    const DcmReference ref_plan = planned.evaluate(phase);
    const Eigen::Vector3d xi_W = ref_plan.xi_W + Eigen::Vector3d(-0.06, 0.03, 0.0);
    const StepAdjustment a = adjuster.solve(plan, phase, (xi_W - ref_plan.xi_W).head<2>());
    std::optional<VrpWaypointOverride> waypoint = push_adjusted_waypoint(a, timing.dz);
    if (waypoint && phase.support == Support::Single) {
      waypoint->v_W = stumble_adapted_vrp(waypoint->v_W, r_W_err, phase.t, timing.t_ss);
    }
    DcmReference ref = ref_plan;
    if (full_recursion) {
      reference.update(plan, waypoint);
      ref = reference.evaluate(phase);
    } else if (waypoint) {
      ref = planned.evaluate(phase, *waypoint);
    }
    const Eigen::Vector3d v_cmd = dcm_tracking_vrp(ref, xi_W, k_xi, b);
    const Eigen::Vector3d F = desired_contact_force(xi_W, v_cmd, 76.4, b);
    benchmark::DoNotOptimize(F.data());
    t += 0.001;
    if (t > duration) {
      t = 0.0;
    }
  }
}

void BM_ReferenceTick(benchmark::State& state) { run(state, false); }
void BM_ReferenceTickFullRecursion(benchmark::State& state) { run(state, true); }

}  // namespace

BENCHMARK(BM_ReferenceTick)->Arg(8)->Arg(20)->Arg(64);
BENCHMARK(BM_ReferenceTickFullRecursion)->Arg(8)->Arg(20)->Arg(64);
