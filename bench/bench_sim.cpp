// lib/sim speed on TORO: simulated ms per wall ms standing on both feet
// and, in the same run, in free fall (no contacts) as the baseline; and the cost of a fresh world (one per episode).
// Each iteration is one episode of 10 s at 1 ms (the fresh world is not timed). The standing robot runs a joint PD with
// a feed-forward computed once, so the timed loop is the simulator (set torques, step, sense) plus a few vector
// operations. Counters: simulated ms per wall ms and per thread-CPU ms (the machine is shared: CPU time is the steadier
// figure). 5 repetitions; read the medians.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <stdexcept>

#include <urdf_parser/urdf_parser.h>

#include "dcmstress/sim/simulator.hpp"
#include "dcmstress/test/toro.hpp"
#include "loop_timer.hpp"
#include "standing_controller.hpp"

namespace {

using namespace dcmstress;
using bench::LoopTimer;

constexpr double kEpisodeSeconds = 10.0;  // s simulated per iteration
constexpr int kRepetitions = 5;

struct Toro {
  Toro()
      : model(test::load_toro_model(DCMSTRESS_SOURCE_DIR)),
        urdf(urdf::parseURDFFile(test::toro_urdf(DCMSTRESS_SOURCE_DIR).string())),
        q_stance(test::toro_nominal_stance(model, DCMSTRESS_SOURCE_DIR)) {
    if (!urdf) throw std::runtime_error("cannot parse " + test::toro_urdf(DCMSTRESS_SOURCE_DIR).string());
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
  config.foot_foot_collision = true;  // as robots/toro/robot.toml
  return config;
}

void BM_StandBothFeet(benchmark::State& state) {
  const Toro& robot = toro();
  sim::Simulator simulator(*robot.urdf, config_of(state));
  const sim::test::StandingController controller(robot.model, robot.q_stance, simulator.config().dt);
  const int steps = static_cast<int>(kEpisodeSeconds / simulator.config().dt);
  for (auto _ : state) {
    simulator.reset(robot.q_stance, Eigen::VectorXd::Zero(robot.model.nv()));
    const Eigen::Vector3d p_W_lfoot0 = simulator.link_pose("l_foot").translation();
    const Eigen::Vector3d p_W_rfoot0 = simulator.link_pose("r_foot").translation();
    sim::RobotState s = simulator.sense();
    const LoopTimer timer;
    for (int k = 0; k < steps; ++k) {
      simulator.set_joint_torques(controller.torques_fixed_feedforward(s.q, s.v));
      simulator.step();
      s = simulator.sense();
    }
    timer.report(state, simulator.time());
    const double slip_l = (simulator.link_pose("l_foot").translation() - p_W_lfoot0).head<2>().norm();
    const double slip_r = (simulator.link_pose("r_foot").translation() - p_W_rfoot0).head<2>().norm();
    state.counters["slip_mm"] = 1e3 * std::max(slip_l, slip_r);
    state.counters["fell"] = simulator.fall() ? 1.0 : 0.0;
    state.counters["fallbacks"] = simulator.solver_fallbacks();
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
    const LoopTimer timer;
    for (int k = 0; k < steps; ++k) {
      simulator.set_joint_torques(tau);
      simulator.step();
      s = simulator.sense();
    }
    timer.report(state, simulator.time());
    benchmark::DoNotOptimize(s);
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
  b->UseManualTime()
      ->Iterations(1)
      ->Repetitions(kRepetitions)
      ->ReportAggregatesOnly(true)
      ->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_StandBothFeet)->Apply(solver_args);
BENCHMARK(BM_FreeFall)->Apply(solver_args);
BENCHMARK(BM_FreshWorld)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);

}  // namespace
