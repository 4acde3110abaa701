// lib/sim speed on TORO: simulated ms per wall ms standing on both feet (8
// contact points) and, in the same run, in free fall (no contacts) as the
// baseline; and the cost of a fresh world (one per episode). Each iteration
// is one episode of 10 s at 1 ms; only the simulator's calls (torques, step,
// sense) are timed, the standing controller's torques are computed outside.
// Run with --benchmark_repetitions (5 by default here) and read the medians.

#include "dcmstress/sim/simulator.hpp"

#include "toro_fixture.hpp"

#include <benchmark/benchmark.h>
#include <urdf_parser/urdf_parser.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>

namespace {

using namespace dcmstress;
using Clock = std::chrono::steady_clock;

constexpr double kEpisodeSeconds = 10.0;  // s simulated per iteration
constexpr int kRepetitions = 5;

struct Toro {
  Toro()
      : model(sim::test::load_toro_model(DCMSTRESS_SOURCE_DIR)),
        urdf(urdf::parseURDFFile(std::filesystem::path(DCMSTRESS_SOURCE_DIR) / "robots/toro/toro.urdf")),
        q_stance(sim::test::toro_nominal_stance(model)) {
    if (!urdf) throw std::runtime_error("cannot parse robots/toro/toro.urdf");
  }
  model::Model model;
  urdf::ModelInterfaceSharedPtr urdf;
  Eigen::VectorXd q_stance;
};

const Toro& toro() {
  static const Toro instance;
  return instance;
}

sim::SimConfig config_of(const benchmark::State& state) {
  sim::SimConfig config;
  config.solver = state.range(0) == 0 ? sim::ContactSolver::kSequentialImpulse : sim::ContactSolver::kMlcpDantzig;
  config.substeps = static_cast<int>(state.range(1));
  return config;
}

void report(benchmark::State& state, double simulated_s, double wall_s) {
  state.SetIterationTime(wall_s);
  state.counters["sim_ms_per_wall_ms"] = simulated_s / wall_s;
  state.counters["us_per_sim_ms"] = 1e3 * wall_s / simulated_s;
}

void BM_StandBothFeet(benchmark::State& state) {
  const Toro& robot = toro();
  sim::Simulator simulator(*robot.urdf, config_of(state));
  const int steps = static_cast<int>(kEpisodeSeconds / simulator.config().dt);
  for (auto _ : state) {
    simulator.reset(robot.q_stance, Eigen::VectorXd::Zero(robot.model.nv()));
    sim::test::StandingController controller(robot.model, robot.q_stance, simulator.config().dt);
    const Eigen::Vector3d p_W_lfoot0 = simulator.link_pose("l_foot").translation();
    const Eigen::Vector3d p_W_rfoot0 = simulator.link_pose("r_foot").translation();
    sim::RobotState s = simulator.sense();
    Clock::duration wall{};
    for (int k = 0; k < steps; ++k) {
      const Eigen::VectorXd tau = controller.torques(s.q, s.v);
      const Clock::time_point t0 = Clock::now();
      simulator.set_joint_torques(tau);
      simulator.step();
      s = simulator.sense();
      wall += Clock::now() - t0;
    }
    report(state, simulator.time(), std::chrono::duration<double>(wall).count());
    const double slip_l = (simulator.link_pose("l_foot").translation() - p_W_lfoot0).head<2>().norm();
    const double slip_r = (simulator.link_pose("r_foot").translation() - p_W_rfoot0).head<2>().norm();
    state.counters["slip_mm"] = 1e3 * std::max(slip_l, slip_r);
    state.counters["fell"] = simulator.fall() ? 1.0 : 0.0;
  }
}

void BM_FreeFall(benchmark::State& state) {
  const Toro& robot = toro();
  sim::Simulator simulator(*robot.urdf, config_of(state));
  const int steps = static_cast<int>(kEpisodeSeconds / simulator.config().dt);
  Eigen::VectorXd q0 = robot.q_stance;
  q0[2] += 1000.0;  // m: 10 s of free fall never reach the ground
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(robot.model.n_joints());
  for (auto _ : state) {
    simulator.reset(q0, Eigen::VectorXd::Zero(robot.model.nv()));
    sim::RobotState s;
    const Clock::time_point t0 = Clock::now();
    for (int k = 0; k < steps; ++k) {
      simulator.set_joint_torques(tau);
      simulator.step();
      s = simulator.sense();
    }
    benchmark::DoNotOptimize(s);
    report(state, simulator.time(), std::chrono::duration<double>(Clock::now() - t0).count());
  }
}

void BM_FreshWorld(benchmark::State& state) {
  const Toro& robot = toro();
  sim::Simulator simulator(*robot.urdf, sim::SimConfig{});
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(robot.model.nv());
  for (auto _ : state) simulator.reset(robot.q_stance, v0);
}

// Args: {solver (0 sequential impulse, 1 MLCP Dantzig), substeps}.
void solver_args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"mlcp", "substeps"})->Args({1, 1})->Args({0, 1})->Args({1, 2})->Args({0, 2});
  b->UseManualTime()->Iterations(1)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_StandBothFeet)->Apply(solver_args);
BENCHMARK(BM_FreeFall)->Apply(solver_args);
BENCHMARK(BM_FreshWorld)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);

}  // namespace
