// Integration test (ctest label `robust`, Bullet and MuJoCo): the QP
// whole-body controller walks what the robot meets unpushed, 10 steps of
// 0.15 m at 0.5/0.1 s: a mass error of -15 % and +15 %, a 10 kg payload at
// the torso and 0.1 m forward, 0.2 m up; an unseen 3 cm step down and up; a
// compliant ground of 2e5 N/m; 10 and 20 ms of latency the controller does
// not know of; 0.02 rad of joint-angle noise. Rough ground is a campaign
// (campaigns/robustness, docs/controller.md). The inverse-dynamics
// controller falls under most of them (results/robustness).

#include <catch2/catch.hpp>

#include <functional>
#include <string>

#include "dcmstress/episode/run_episode.hpp"
#include "episode_fixture.hpp"

using namespace dcmstress;

namespace {

struct World {
  const char* name;
  std::function<void(episode::EpisodeSpec&)> apply;
};

const char* name_of(sim::EngineKind engine) { return engine == sim::EngineKind::kMujoco ? "MuJoCo" : "Bullet"; }

}  // namespace

TEST_CASE("the QP controller walks 10 steps under model error, unseen ground and sensing", "[episode][robust]") {
  const sim::EngineKind engine = GENERATE(sim::EngineKind::kBullet, sim::EngineKind::kMujoco);
  const World world =
      GENERATE(World{"mass x0.85", [](episode::EpisodeSpec& s) { s.model.mass_scale = 0.85; }},
               World{"mass x1.15", [](episode::EpisodeSpec& s) { s.model.mass_scale = 1.15; }},
               World{"10 kg at the torso", [](episode::EpisodeSpec& s) { s.model.payload_mass = 10.0; }},
               World{"10 kg 0.1 m forward, 0.2 m up",
                     [](episode::EpisodeSpec& s) {
                       s.model.payload_mass = 10.0;
                       s.model.payload_point = Eigen::Vector3d(0.1, 0.0, 0.2);
                     }},
               World{"3 cm step down", [](episode::EpisodeSpec& s) { s.ground.step_height = -0.03; }},
               World{"3 cm step up", [](episode::EpisodeSpec& s) { s.ground.step_height = 0.03; }},
               World{"2e5 N/m ground", [](episode::EpisodeSpec& s) { s.ground.stiffness = 2e5; }},
               World{"10 ms latency", [](episode::EpisodeSpec& s) { s.sensing.latency = 0.01; }},
               World{"20 ms latency", [](episode::EpisodeSpec& s) { s.sensing.latency = 0.02; }},
               World{"0.02 rad joint noise", [](episode::EpisodeSpec& s) { s.sensing.joint_position_noise = 0.02; }});
  episode::EpisodeSpec spec;
  spec.engine = engine;
  spec.controller = control::WholeBodyKind::Qp;
  world.apply(spec);
  const episode::EpisodeResult r = episode::run_episode(test::toro(), spec);
  INFO(name_of(engine) << ", " << world.name << ": " << r.reason << " after " << r.steps_completed
                       << " steps, RMS DCM error " << r.rms_dcm_error << " m");
  CHECK(r.outcome == episode::Outcome::Recovered);
  CHECK(r.steps_completed == 11);
  CHECK(r.controller == control::WholeBodyKind::Qp);
}

namespace {

/// The smallest distance (m) of the stance foot's commanded CoP inside its
/// sole polygon over the single-support ticks of the walk.
class StanceCopMargin final : public episode::EpisodeObserver {
 public:
  explicit StanceCopMargin(const dcm::ConvexPolygon& sole) : sole_(sole) {}
  void on_tick(const episode::TickRecord& r) override {
    const control::TickLog& log = *r.control;
    if (log.phase.support != dcm::Support::Single || log.phase.t < 0.0) return;
    const int stance = log.f_W_foot[0].z() > log.f_W_foot[1].z() ? 0 : 1;
    const Eigen::Vector3d p_W(log.cop_W_foot[stance].x(), log.cop_W_foot[stance].y(), log.p_W_sole[stance].z());
    const Eigen::Vector2d p_sole = (log.R_W_sole[stance].transpose() * (p_W - log.p_W_sole[stance])).head<2>();
    for (std::size_t j = 0; j < sole_.size(); ++j) {
      const dcm::HalfPlane e = sole_.half_plane(j);
      min_margin = std::min(min_margin, e.offset - e.normal.dot(p_sole));
    }
    ++ticks;
  }
  double min_margin = 1.0;
  long ticks = 0;

 private:
  dcm::ConvexPolygon sole_;
};

}  // namespace

TEST_CASE("the QP controller's nominal walk: torques within 0.80 of the effort, the CoP 1.5 cm inside the sole",
          "[episode][robust]") {
  const sim::EngineKind engine = GENERATE(sim::EngineKind::kBullet, sim::EngineKind::kMujoco);
  episode::EpisodeSpec spec;
  spec.engine = engine;
  spec.controller = control::WholeBodyKind::Qp;
  StanceCopMargin cop(dcm::ConvexPolygon::from_vertices(test::toro().config.feet.left.polygon));
  const episode::EpisodeResult r = episode::run_episode(test::toro(), spec, &cop);
  INFO(name_of(engine) << ": " << r.reason << ", peak torque fraction " << *r.indicators.peak_torque_fraction
                       << ", least commanded CoP margin " << cop.min_margin << " m over " << cop.ticks << " ticks");
  CHECK(r.outcome == episode::Outcome::Recovered);
  CHECK(cop.ticks > 4000);
  CHECK(*r.indicators.peak_torque_fraction <= 0.80 + 1e-9);
  CHECK(cop.min_margin >= 0.015);
}

TEST_CASE("the QP controller told of the delay walks 20 and 40 ms of latency (unknown, 40 ms falls)",
          "[episode][robust]") {
  const sim::EngineKind engine = GENERATE(sim::EngineKind::kBullet, sim::EngineKind::kMujoco);
  const double latency = GENERATE(0.02, 0.04);
  robot::RobotAssets robot = test::toro();
  robot.config.controller_latency = latency;  // robot.toml [controller] latency
  episode::EpisodeSpec spec;
  spec.engine = engine;
  spec.controller = control::WholeBodyKind::Qp;
  spec.sensing.latency = latency;
  const episode::EpisodeResult r = episode::run_episode(robot, spec);
  INFO(name_of(engine) << ", " << latency << " s known: " << r.reason << " after " << r.steps_completed
                       << " steps, max DCM error " << r.max_dcm_error << " m");
  CHECK(r.outcome == episode::Outcome::Recovered);
  CHECK(r.steps_completed == 11);
}
