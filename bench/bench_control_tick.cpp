// One walking-controller tick (everything between sense and apply: model
// update and mass matrix, Fig. 1 pipeline, wrench distribution, torques) on
// TORO, at states of a real walk recorded from Bullet.

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "dcmstress/control/walking_controller.hpp"
#include "dcmstress/episode/run_episode.hpp"
#include "dcmstress/test/toro.hpp"

namespace {

using namespace dcmstress;

struct Recorded {
  double t;
  Eigen::VectorXd q, v;
  std::array<double, 2> fz;
};

/// Records the measured states of a 4-step walk.
class StateRecorder : public episode::EpisodeObserver {
 public:
  void on_tick(const episode::TickRecord& r) override {
    states.push_back({r.control->t, r.state->q, r.state->v, {r.state->feet[0].f_W.z(), r.state->feet[1].f_W.z()}});
  }
  std::vector<Recorded> states;
};

void BM_ControllerTick(benchmark::State& state) {
  const test::RobotAssets& robot = test::toro_assets(DCMSTRESS_SOURCE_DIR);
  episode::EpisodeSpec spec;
  spec.gait.steps = 4;
  StateRecorder recorder;
  episode::run_episode(robot, spec, &recorder);

  // Arg 0: the inverse-dynamics controller, 1: the QP controller, on the same recorded states.
  control::ControllerConfig config =
      test::toro_controller_config(spec.t_ss, spec.t_ds, spec.strategy, DCMSTRESS_SOURCE_DIR);
  config.kind = state.range(0) == 1 ? control::WholeBodyKind::Qp : control::WholeBodyKind::InverseDynamics;
  state.SetLabel(std::string(control::to_string(config.kind)));
  const dcm::FootstepPlan plan = episode::episode_plan(robot, spec);
  std::size_t k = 0;
  std::unique_ptr<control::WalkingController> controller;
  for (auto _ : state) {
    if (k == 0) {
      state.PauseTiming();
      controller = std::make_unique<control::WalkingController>(robot.model, config, plan, robot.q_nominal);
      state.ResumeTiming();
    }
    const Recorded& s = recorder.states[k];
    benchmark::DoNotOptimize(controller->tick(s.t, s.q, s.v, s.fz).data());
    k = (k + 1) % recorder.states.size();
  }
}
BENCHMARK(BM_ControllerTick)->Arg(0)->Arg(1);

}  // namespace
