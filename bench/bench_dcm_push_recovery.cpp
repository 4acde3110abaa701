// One push recovery solve (seed paper section IV): ankle set, projection of
// the DCM error, f_step, footstep adjustment and clamping. The paper needed
// 10 us on TORO's computer; the target here is 0.5 us.
#include <benchmark/benchmark.h>

#include <array>

#include "bench_dcm_walk.hpp"
#include "dcmstress/dcm/step_adjuster.hpp"

namespace {

using namespace dcmstress::dcm;

void run(benchmark::State& state, Support support) {
  const Timing timing{0.6, 0.2, 0.85};
  const FootstepPlan plan = dcmstress::bench::straight_walk(20);
  const StepAdjuster adjuster(timing, ConvexPolygon::rectangle(0.05, 0.03));
  const double duration = support == Support::Single ? timing.t_ss : timing.t_ds;
  // Errors outside the ankle set, so that every solve projects, adjusts and clamps.
  const std::array<Eigen::Vector2d, 4> errors{Eigen::Vector2d(-0.08, 0.03), Eigen::Vector2d(0.06, -0.05),
                                              Eigen::Vector2d(0.02, 0.09), Eigen::Vector2d(-0.04, -0.07)};
  std::size_t k = 0;
  for (auto _ : state) {
    const Phase phase{5, support, duration * static_cast<double>(k % 97) / 97.0};
    const StepAdjustment a = adjuster.solve(plan, phase, errors[k % errors.size()]);
    benchmark::DoNotOptimize(a.p_W_adjusted.data());
    ++k;
  }
}

void BM_PushRecoverySingleSupport(benchmark::State& state) { run(state, Support::Single); }
void BM_PushRecoveryDoubleSupport(benchmark::State& state) { run(state, Support::Double); }

}  // namespace

BENCHMARK(BM_PushRecoverySingleSupport);
BENCHMARK(BM_PushRecoveryDoubleSupport);
