// What branching a member from a shared prefix costs (docs/campaigns.md,
// "Shared prefixes"), on TORO walking on Bullet: a trunk (an EpisodeRun)
// advanced 2 s, then per iteration
//   BM_ForkOnly:        fork a child that answers at once, and wait for it;
//   BM_StepsInFork:     fork a child that simulates 200 more steps;
//   BM_StepsInProcess:  the same 200 steps in this process, as the baseline
//                       (on a fresh trunk per iteration, not timed).
// The fork and the copy-on-write of the pages a member writes are the
// difference of the last two; compare it with a member's cost (about 2.5 s
// simulated, ~180 ms). 5 repetitions; read the medians.

#include <benchmark/benchmark.h>

#include <memory>

#include "dcmstress/episode/episode_run.hpp"
#include "dcmstress/executor/fork_server.hpp"
#include "dcmstress/test/toro.hpp"

namespace {

using namespace dcmstress;

constexpr long kTrunkSteps = 2000;  // 0.5 s standing and 1.5 s of walk
constexpr long kMemberSteps = 200;  // simulated after the branch
constexpr int kRepetitions = 5;

episode::EpisodeSpec walk() {
  episode::EpisodeSpec spec;
  spec.gait.steps = 6;
  spec.stand_time = 0.5;
  return spec;
}

std::unique_ptr<episode::EpisodeRun> trunk() {
  auto run = std::make_unique<episode::EpisodeRun>(test::toro_assets(DCMSTRESS_SOURCE_DIR), walk());
  run->advance_to(kTrunkSteps);
  return run;
}

void BM_ForkOnly(benchmark::State& state) {
  const auto run = trunk();
  for (auto _ : state) benchmark::DoNotOptimize(executor::run_in_fork([] { return std::string(); }));
}

void BM_StepsInFork(benchmark::State& state) {
  const auto run = trunk();
  for (auto _ : state) {
    benchmark::DoNotOptimize(executor::run_in_fork([&] {
      run->advance_to(kTrunkSteps + kMemberSteps);
      return std::to_string(run->steps());
    }));
  }
}

void BM_StepsInProcess(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    const auto run = trunk();
    state.ResumeTiming();
    run->advance_to(kTrunkSteps + kMemberSteps);
    benchmark::DoNotOptimize(run->steps());
  }
}

}  // namespace

BENCHMARK(BM_ForkOnly)->Unit(benchmark::kMillisecond)->Repetitions(kRepetitions)->UseRealTime();
BENCHMARK(BM_StepsInFork)->Unit(benchmark::kMillisecond)->Repetitions(kRepetitions)->UseRealTime();
BENCHMARK(BM_StepsInProcess)->Unit(benchmark::kMillisecond)->Repetitions(kRepetitions)->UseRealTime();
