// The two whole-body engines side by side on TORO, in one run: CPU
// microseconds per simulated ms standing on both feet (a joint PD with a
// feed-forward computed once, so the timed loop is the simulator) and for a
// whole walking episode (10 steps of 0.15 m at T_SS/T_DS 0.5/0.1 s through
// lib/episode: the simulator and the walking controller). Each iteration is
// one episode; 5 repetitions, read the medians. Counters: thread-CPU
// microseconds per simulated ms (the steadier figure on a shared machine) and
// simulated ms per wall ms. And the cost of a new simulator (the model built).

#include <benchmark/benchmark.h>

#include "dcmstress/episode/run_episode.hpp"
#include "dcmstress/sim/simulator.hpp"
#include "dcmstress/test/toro.hpp"
#include "loop_timer.hpp"
#include "standing_controller.hpp"

namespace {

using namespace dcmstress;
using bench::LoopTimer;

constexpr double kStandSeconds = 10.0;  // s simulated per standing iteration
constexpr int kRepetitions = 5;

sim::EngineKind engine_of(const benchmark::State& state) {
  return state.range(0) == 0 ? sim::EngineKind::kBullet : sim::EngineKind::kMujoco;
}

/// TORO from robots/toro, its simulator settings on the engine of the benchmark's argument.
robot::RobotAssets toro_on(const benchmark::State& state) {
  robot::RobotAssets robot = test::toro_assets(DCMSTRESS_SOURCE_DIR);
  robot.config.sim.engine = engine_of(state);
  return robot;
}

void BM_Stand(benchmark::State& state) {
  const robot::RobotAssets robot = toro_on(state);
  sim::Simulator simulator(*robot.urdf, robot.config.sim);
  const sim::test::StandingController controller(robot.model, robot.q_nominal, simulator.config().dt);
  const int steps = static_cast<int>(kStandSeconds / simulator.config().dt);
  for (auto _ : state) {
    simulator.reset(robot.q_nominal, Eigen::VectorXd::Zero(robot.model.nv()));
    sim::RobotState s = simulator.sense();
    const LoopTimer timer;
    for (int k = 0; k < steps; ++k) {
      simulator.set_joint_torques(controller.torques_fixed_feedforward(s.q, s.v));
      simulator.step();
      s = simulator.sense();
    }
    timer.report(state, simulator.time());
    state.counters["fell"] = simulator.fall() ? 1.0 : 0.0;
  }
}

void BM_WalkingEpisode(benchmark::State& state) {
  const robot::RobotAssets robot = toro_on(state);
  episode::EpisodeSpec spec;
  spec.engine = engine_of(state);
  spec.gait.steps = 10;
  for (auto _ : state) {
    const LoopTimer timer;
    const episode::EpisodeResult result = episode::run_episode(robot, spec);
    timer.report(state, result.end_time);
    state.counters["recovered"] = result.outcome == episode::Outcome::Recovered ? 1.0 : 0.0;
  }
}

/// What an episode pays before its first step: a Simulator built from the
/// URDF (MuJoCo: the model compiled) and reset to the stance.
void BM_NewSimulator(benchmark::State& state) {
  const robot::RobotAssets robot = toro_on(state);
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(robot.model.nv());
  for (auto _ : state) {
    sim::Simulator simulator(*robot.urdf, robot.config.sim);
    simulator.reset(robot.q_nominal, v0);
    benchmark::DoNotOptimize(simulator.time());
  }
}

// Arg: engine (0 Bullet, 1 MuJoCo).
void engine_args(benchmark::internal::Benchmark* b) {
  b->ArgName("mujoco")->Arg(0)->Arg(1);
  b->UseManualTime()
      ->Iterations(1)
      ->Repetitions(kRepetitions)
      ->ReportAggregatesOnly(true)
      ->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_Stand)->Apply(engine_args);
BENCHMARK(BM_WalkingEpisode)->Apply(engine_args);
BENCHMARK(BM_NewSimulator)
    ->ArgName("mujoco")
    ->Arg(0)
    ->Arg(1)
    ->Repetitions(kRepetitions)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMillisecond);

}  // namespace
