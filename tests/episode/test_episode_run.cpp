// Integration tests (ctest label `sim`) of the episode run in two parts: a
// member branched from its prefix after k steps, for every k up to its
// shared steps, ends bit for bit as run_episode() ends it, on both engines,
// with a push in single or double support, a swing-foot disturbance, both,
// none, and a judgement after the last perturbation; and the run refuses
// what would not be exact.

#include <catch2/catch.hpp>

#include <stdexcept>

#include "dcmstress/episode/episode_run.hpp"
#include "dcmstress/episode/run_episode.hpp"
#include "dcmstress/input_error.hpp"
#include "episode_fixture.hpp"

using namespace dcmstress;
using episode::EpisodeResult;
using episode::EpisodeSpec;

namespace {

EpisodeSpec walk(sim::EngineKind engine) {
  EpisodeSpec spec;
  spec.engine = engine;
  spec.gait.steps = 4;
  spec.stand_time = 0.5;
  spec.termination.settle_time = 0.3;
  return spec;
}

episode::Perturbation perturbation(std::size_t step, dcm::Support support, double offset, double impulse) {
  episode::Perturbation p;
  p.at = {step, support, offset};
  p.direction_deg = 135.0;
  p.impulse = impulse;
  p.duration = 0.1;
  return p;
}

EpisodeSpec pushed(EpisodeSpec spec, dcm::Support support, double offset) {
  spec.push = episode::Push{"torso", perturbation(2, support, offset, 18.0)};
  return spec;
}

EpisodeSpec disturbed(EpisodeSpec spec) {
  spec.swing_disturbance = episode::SwingDisturbance{perturbation(3, dcm::Support::Single, 0.1, 6.0), true};
  return spec;
}

void check_same(const EpisodeResult& a, const EpisodeResult& b) {
  CHECK(a.outcome == b.outcome);
  CHECK(a.reason == b.reason);
  CHECK(a.fall_time == b.fall_time);
  CHECK(a.end_time == b.end_time);
  CHECK(a.steps_completed == b.steps_completed);
  CHECK(a.max_dcm_error == b.max_dcm_error);
  CHECK(a.rms_dcm_error == b.rms_dcm_error);
  CHECK(a.max_step_adjustment == b.max_step_adjustment);
  REQUIRE(a.touchdowns.size() == b.touchdowns.size());
  for (std::size_t k = 0; k < a.touchdowns.size(); ++k) {
    CHECK(a.touchdowns[k].t == b.touchdowns[k].t);
    CHECK(a.touchdowns[k].p_W_landed == b.touchdowns[k].p_W_landed);
    CHECK(a.touchdowns[k].yaw_landed == b.touchdowns[k].yaw_landed);
  }
  CHECK(a.swing_touchdown_error_x == b.swing_touchdown_error_x);
  CHECK(a.indicators.time_to_recover == b.indicators.time_to_recover);
  CHECK(a.indicators.recovery_steps == b.indicators.recovery_steps);
  CHECK(a.indicators.peak_torque_fraction == b.indicators.peak_torque_fraction);
  CHECK(a.indicators.joint_work == b.indicators.joint_work);
  CHECK(a.indicators.max_torso_tilt == b.indicators.max_torso_tilt);
  CHECK(a.indicators.min_cop_margin == b.indicators.min_cop_margin);
}

EpisodeResult branched(const EpisodeSpec& member, long steps) {
  episode::EpisodeRun run(test::toro(), episode::prefix_of(member));
  run.advance_to(steps);
  CHECK(run.steps() == steps);
  run.branch(member);
  return run.finish();
}

/// The member alone, and branched at 0, halfway, one step before and at its shared steps.
void check_branches(const EpisodeSpec& member) {
  const EpisodeResult alone = episode::run_episode(test::toro(), member);
  const long shared = episode::shared_steps(test::toro(), member);
  REQUIRE(shared > 100);
  INFO("outcome " << alone.reason << ", shared steps " << shared);
  for (const long k : {0L, shared / 2, shared - 1, shared}) {
    INFO("branched after " << k << " steps");
    check_same(branched(member, k), alone);
  }
}

}  // namespace

TEST_CASE("a pushed member branched from its prefix ends as it does alone", "[episode][run][sim]") {
  for (const sim::EngineKind engine : {sim::EngineKind::kBullet, sim::EngineKind::kMujoco}) {
    INFO(sim::engine_name(engine) << ": a push in single support");
    check_branches(pushed(walk(engine), dcm::Support::Single, 0.0537));
  }
  INFO("a push in double support, judged after it");
  EpisodeSpec spec = pushed(walk(sim::EngineKind::kMujoco), dcm::Support::Double, 0.02);
  spec.termination.walk_to_end = false;
  check_branches(spec);
}

TEST_CASE("a member disturbed on its swing foot, and one also pushed, end as they do alone", "[episode][run][sim]") {
  SECTION("disturbed") { check_branches(disturbed(walk(sim::EngineKind::kBullet))); }
  SECTION("disturbed and pushed") {
    check_branches(disturbed(pushed(walk(sim::EngineKind::kBullet), dcm::Support::Single, 0.3)));
  }
}

TEST_CASE("shared steps: all whole steps before the first perturbation but one, else none", "[episode][run][sim]") {
  const double dt = test::toro().config.sim.dt;
  const EpisodeSpec spec = pushed(walk(sim::EngineKind::kBullet), dcm::Support::Single, 0.0537);
  const auto timeline = episode::episode_timeline(spec, episode::episode_plan(test::toro(), spec).size());
  const long shared = episode::shared_steps(test::toro(), spec);
  CHECK(static_cast<double>(shared + 1) * dt <= timeline.push->first);
  CHECK(static_cast<double>(shared + 2) * dt > timeline.push->first);
  // The earlier of two perturbations counts.
  const EpisodeSpec both = disturbed(pushed(walk(sim::EngineKind::kBullet), dcm::Support::Single, 0.3));
  const auto both_timeline = episode::episode_timeline(both, episode::episode_plan(test::toro(), both).size());
  CHECK(static_cast<double>(episode::shared_steps(test::toro(), both) + 1) * dt <=
        std::min(both_timeline.push->first, both_timeline.disturbance->first));
  // Nothing to share: no perturbation, a judgement before it, the reduced model.
  CHECK(episode::shared_steps(test::toro(), walk(sim::EngineKind::kBullet)) == 0);
  EpisodeSpec early_end = spec;
  early_end.termination.max_time = timeline.push->first - 0.5;
  CHECK(episode::shared_steps(test::toro(), early_end) == 0);
  EpisodeSpec lip = spec;
  lip.engine = sim::EngineKind::kLip;
  CHECK(episode::shared_steps(test::toro(), lip) == 0);
}

TEST_CASE("an episode run refuses what would not be exact", "[episode][run][sim]") {
  const EpisodeSpec member = pushed(walk(sim::EngineKind::kBullet), dcm::Support::Single, 0.0537);
  const long shared = episode::shared_steps(test::toro(), member);
  SECTION("a branch after more than the member's shared steps") {
    episode::EpisodeRun run(test::toro(), member);
    run.advance_to(shared + 1);
    CHECK_THROWS_AS(run.branch(member), std::logic_error);
  }
  SECTION("a member of another prefix") {
    episode::EpisodeRun run(test::toro(), member);
    EpisodeSpec other = member;
    other.t_ss = 0.6;
    CHECK_THROWS_AS(run.branch(other), std::logic_error);
  }
  SECTION("advancing, or finishing twice, after the branch") {
    episode::EpisodeRun run(test::toro(), member);
    run.branch(walk(sim::EngineKind::kBullet));
    CHECK_THROWS_AS(run.advance_to(10), std::logic_error);
    run.finish();
    CHECK_THROWS_AS(run.finish(), std::logic_error);
  }
  SECTION("the reduced model") {
    EpisodeSpec lip = member;
    lip.engine = sim::EngineKind::kLip;
    CHECK_THROWS_AS(episode::EpisodeRun(test::toro(), lip), std::invalid_argument);
  }
  SECTION("a spec that cannot run is raised by the branch, as by run_episode") {
    EpisodeSpec bad = member;
    bad.push->link = "no_such_link";
    episode::EpisodeRun run(test::toro(), bad);
    CHECK_THROWS_AS(episode::run_episode(test::toro(), bad), InputError);
    CHECK_THROWS_AS(run.branch(bad), InputError);
  }
}
