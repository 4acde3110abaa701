// Cost of the controller's per-tick model work on TORO at the nominal stance
// of robots/toro/robot.toml with a random velocity. Run with
// --benchmark_repetitions=10 --benchmark_report_aggregates_only=true and read
// the medians.

#include <benchmark/benchmark.h>

#include <random>

#include "dcmstress/model/center_of_mass.hpp"
#include "dcmstress/model/dynamics.hpp"
#include "dcmstress/model/kinematics.hpp"
#include "dcmstress/model/update.hpp"
#include "dcmstress/test/toro.hpp"

namespace {

using namespace dcmstress::model;

struct MeasuredState {
  MeasuredState()
      : model(dcmstress::test::load_toro_model(DCMSTRESS_SOURCE_DIR)),
        data(model),
        J_lsole(6, model.nv()),
        J_rsole(6, model.nv()),
        J_torso(6, model.nv()),
        J_com(3, model.nv()) {
    l_sole = *model.find_frame("l_sole");
    r_sole = *model.find_frame("r_sole");
    torso = *model.find_frame("torso");
    q = dcmstress::test::toro_nominal_stance(model, DCMSTRESS_SOURCE_DIR);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> unit(-0.5, 0.5);
    v.resize(model.nv());
    for (auto& x : v) {
      x = unit(rng);
    }
  }

  Model model;
  Data data;
  FrameId l_sole = 0, r_sole = 0, torso = 0;
  Eigen::VectorXd q, v;
  Eigen::MatrixXd J_lsole, J_rsole, J_torso, J_com;
};

// The controller's tick: kinematics with velocities, CoM and its velocity,
// gravity, both sole Jacobians, the torso Jacobian and the CoM Jacobian.
void BM_ModelTick(benchmark::State& state) {
  MeasuredState s;
  for (auto _ : state) {
    update(s.model, s.data, s.q, s.v);
    const Eigen::Vector3d v_W_com = com_velocity(s.model, s.data);
    frame_jacobian(s.model, s.data, s.l_sole, s.J_lsole);
    frame_jacobian(s.model, s.data, s.r_sole, s.J_rsole);
    frame_jacobian(s.model, s.data, s.torso, s.J_torso);
    com_jacobian(s.model, s.data, s.J_com);
    benchmark::DoNotOptimize(v_W_com);
    benchmark::DoNotOptimize(s.data.g.data());
    benchmark::DoNotOptimize(s.J_lsole.data());
    benchmark::DoNotOptimize(s.J_rsole.data());
    benchmark::DoNotOptimize(s.J_torso.data());
    benchmark::DoNotOptimize(s.J_com.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ModelTick);

void BM_Update(benchmark::State& state) {
  MeasuredState s;
  for (auto _ : state) {
    update(s.model, s.data, s.q, s.v);
    benchmark::DoNotOptimize(s.data.g.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Update);

void BM_MassMatrix(benchmark::State& state) {
  MeasuredState s;
  forward_kinematics(s.model, s.data, s.q);
  for (auto _ : state) {
    mass_matrix(s.model, s.data);
    benchmark::DoNotOptimize(s.data.M.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_MassMatrix);

void BM_NonlinearEffects(benchmark::State& state) {
  MeasuredState s;
  forward_kinematics(s.model, s.data, s.q, s.v);
  for (auto _ : state) {
    nonlinear_effects(s.model, s.data);
    benchmark::DoNotOptimize(s.data.h.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_NonlinearEffects);

}  // namespace
