// Episode files: campaigns/episode-example.toml gives every key its
// documented value, an empty file the defaults; keys override; a push takes
// exactly one of impulse and force; unknown keys are refused with the
// nearest valid one; SS and DS are the only phases.

#include <catch2/catch.hpp>

#include <numbers>
#include <string>

#include "../input_error_message.hpp"
#include "dcmstress/episode/engine_support.hpp"
#include "dcmstress/episode/episode_toml.hpp"

using Catch::Matchers::Contains;
using namespace dcmstress::episode;
using dcmstress::control::Stepping;
using dcmstress::dcm::Support;
using dcmstress::test::input_error_message;

namespace {

EpisodeSpec parse(const std::string& text) { return parse_episode_spec(text, "e.toml"); }

std::string error_of(const std::string& text) {
  return input_error_message([&] { parse(text); });
}

}  // namespace

TEST_CASE("the example episode file holds the documented values", "[episode_toml]") {
  const EpisodeSpec s = load_episode_spec("campaigns/episode-example.toml");
  CHECK(s.robot == "robots/toro");
  CHECK(s.engine == dcmstress::sim::EngineKind::kBullet);
  CHECK(s.strategy.stepping == Stepping::SingleAndDouble);
  CHECK(s.strategy.stumble_recovery);
  CHECK(s.stand_time == 1.5);
  CHECK(s.gait.steps == 10);
  CHECK(s.gait.step_length == 0.15);
  CHECK(s.gait.step_lateral == 0.0);
  CHECK(s.step_width == 0.226);
  CHECK(s.gait.turn == 0.0);
  CHECK(s.t_ss == 0.5);
  CHECK(s.t_ds == 0.1);
  CHECK(s.swing_apex == 0.06);
  REQUIRE(s.push);
  CHECK(s.push->link == "torso");
  CHECK(s.push->force.at.step == 3);
  CHECK(s.push->force.at.support == Support::Single);
  CHECK(s.push->force.at.offset == 0.05);
  CHECK(s.push->force.direction_deg == 180.0);
  CHECK(s.push->force.impulse == 28.0);
  CHECK(s.push->force.duration == 0.1);
  CHECK(s.push->force.point == Eigen::Vector3d::Zero());
  CHECK_FALSE(s.swing_disturbance);  // commented out in the example
  CHECK(s.termination.settle_time == 1.0);
  CHECK(s.termination.walk_to_end);
  CHECK(s.termination.dcm_error_bound == 0.05);
  CHECK(s.termination.hold_time == 0.5);
  CHECK(s.termination.max_time == 120.0);
}

TEST_CASE("an empty episode file is the defaults: no push, no disturbance", "[episode_toml]") {
  const EpisodeSpec s = parse("");
  const EpisodeSpec d;
  CHECK(s.robot == d.robot);
  CHECK(s.strategy.stepping == d.strategy.stepping);
  CHECK(s.stand_time == d.stand_time);
  CHECK(s.gait.steps == d.gait.steps);
  CHECK_FALSE(s.step_width);
  CHECK(s.t_ss == d.t_ss);
  CHECK_FALSE(s.push);
  CHECK_FALSE(s.swing_disturbance);
  CHECK(s.termination.max_time == d.termination.max_time);
}

TEST_CASE("keys override the defaults", "[episode_toml]") {
  const EpisodeSpec s = parse(
      "robot = \"robots/other\"\nstrategy = \"ankle+stepping-ss\"\nstumble_recovery = false\nstand_time = 0.5\n"
      "[gait]\nsteps = 4\nstep_length = -0.1\nstep_lateral = 0.05\nturn_deg = 10\nt_ss = 0.7\nt_ds = 0.2\n"
      "swing_apex = 0.1\n"
      "[push]\nlink = \"pelvis\"\nstep = 2\nphase = \"DS\"\noffset = 0.02\ndirection_deg = 90\nimpulse = 12.5\n"
      "duration = 0.05\npoint = [0.1, 0, 0.2]\n"
      "[swing_disturbance]\nstep = 3\noffset = 0.3\ndirection_deg = 0\nforce = 200\nduration = 0.05\n"
      "[termination]\nsettle_time = 2\nwalk_to_end = false\ndcm_error_bound = 0.1\nhold_time = 0.25\nmax_time = 30\n");
  CHECK(s.robot == "robots/other");
  CHECK(s.strategy.stepping == Stepping::SingleSupportOnly);
  CHECK_FALSE(s.strategy.stumble_recovery);
  CHECK(s.stand_time == 0.5);
  CHECK(s.gait.steps == 4);
  CHECK(s.gait.step_length == -0.1);
  CHECK(s.gait.step_lateral == 0.05);
  CHECK(s.gait.turn == Approx(10 * std::numbers::pi / 180));
  CHECK_FALSE(s.step_width);
  CHECK(s.t_ss == 0.7);
  CHECK(s.t_ds == 0.2);
  CHECK(s.swing_apex == 0.1);
  REQUIRE(s.push);
  CHECK(s.push->link == "pelvis");
  CHECK(s.push->force.at.step == 2);
  CHECK(s.push->force.at.support == Support::Double);
  CHECK(s.push->force.at.offset == 0.02);
  CHECK(s.push->force.direction_deg == 90.0);
  CHECK(s.push->force.impulse == 12.5);
  CHECK(s.push->force.duration == 0.05);
  CHECK(s.push->force.point == Eigen::Vector3d(0.1, 0.0, 0.2));
  REQUIRE(s.swing_disturbance);
  CHECK(s.swing_disturbance->at_sole);
  CHECK(s.swing_disturbance->force.at.support == Support::Single);
  CHECK(s.swing_disturbance->force.at.step == 3);
  CHECK(s.swing_disturbance->force.impulse == Approx(200 * 0.05));  // force x duration
  CHECK(s.termination.settle_time == 2.0);
  CHECK_FALSE(s.termination.walk_to_end);
  CHECK(s.termination.dcm_error_bound == 0.1);
  CHECK(s.termination.hold_time == 0.25);
  CHECK(s.termination.max_time == 30.0);

  const EpisodeSpec at_point =
      parse("[swing_disturbance]\nstep = 3\ndirection_deg = 0\nimpulse = 5\npoint = [0, 0, -0.1]\n");
  CHECK_FALSE(at_point.swing_disturbance->at_sole);
  CHECK(at_point.swing_disturbance->force.point == Eigen::Vector3d(0.0, 0.0, -0.1));
  CHECK(at_point.swing_disturbance->force.at.offset == 0.05);
  CHECK(parse("[push]\nstep = 3\ndirection_deg = 0\nimpulse = 5\n").push->force.at.support == Support::Single);
}

TEST_CASE("a perturbation takes exactly one of impulse and force", "[episode_toml]") {
  CHECK(error_of("[push]\nstep = 3\ndirection_deg = 0\nimpulse = 5\nforce = 50\n") ==
        "e.toml:4: push.impulse: give exactly one of impulse [N s] and force [N]");
  CHECK_THAT(error_of("[push]\nstep = 3\ndirection_deg = 0\n"),
             Contains("e.toml:1: push.impulse: give exactly one of impulse [N s] and force [N]"));
  CHECK_THAT(error_of("[swing_disturbance]\nstep = 3\ndirection_deg = 0\n"),
             Contains("swing_disturbance.impulse: give exactly one of impulse [N s] and force [N]"));
  CHECK(parse("[push]\nstep = 3\ndirection_deg = 0\nforce = 50\n").push->force.impulse == Approx(5.0));
  CHECK_THAT(error_of("[push]\nstep = 3\ndirection_deg = 0\nforce = 0\n"), Contains("push.force: 0 is out of range"));
  CHECK_THAT(error_of("[push]\nstep = 3\nimpulse = 5\n"), Contains("push.direction_deg: missing key"));
  CHECK_THAT(error_of("[push]\ndirection_deg = 0\nimpulse = 5\n"), Contains("push.step: missing key"));
}

TEST_CASE("unknown keys are refused with the nearest valid one", "[episode_toml]") {
  CHECK_THAT(error_of("stand_tme = 1\n"), Contains("e.toml:1: stand_tme: unknown key (did you mean 'stand_time'?"));
  CHECK_THAT(error_of("[push]\nstep = 3\ndirection_deg = 0\nimpuls = 5\n"),
             Contains("e.toml:4: push.impuls: unknown key (did you mean 'impulse'?"));
  CHECK_THAT(error_of("[swing_disturbance]\nstep = 3\nphase = \"SS\"\n"),
             Contains("e.toml:3: swing_disturbance.phase: unknown key"));
  CHECK_THAT(error_of("[termination]\nmax_tim = 3\n"),
             Contains("e.toml:2: termination.max_tim: unknown key (did you mean 'max_time'?"));
  CHECK_THAT(error_of("strategy = \"ankle+stepping/no-stumble\"\n"),
             Contains("e.toml:1: strategy: 'ankle+stepping/no-stumble' is not a strategy (allowed: ankle, "
                      "ankle+stepping, ankle+stepping-ss)"));
  CHECK_THAT(error_of("[push]\nstep = 3\nphase = \"XS\"\ndirection_deg = 0\nimpulse = 5\n"),
             Contains("e.toml:3: push.phase: 'XS' is not a phase (allowed: SS, DS)"));
}

TEST_CASE("the engine is one this build has, named in the file's line", "[episode_toml]") {
  CHECK(parse("engine = \"bullet\"\n").engine == dcmstress::sim::EngineKind::kBullet);
  CHECK(parse("").engine == dcmstress::sim::EngineKind::kBullet);
  CHECK_THAT(error_of("stand_time = 1\nengine = \"ode\"\n"),
             Contains("e.toml:2: engine: 'ode' is not an engine (allowed: bullet"));
  CHECK_THAT(error_of("engine = 3\n"), Contains("e.toml:1: engine"));
  CHECK(input_error_message([] {
          parse_engine("Bullet", "--engine");
        }).starts_with("--engine: 'Bullet' is not an engine (allowed: "));
}

TEST_CASE("SS and DS are the phases", "[episode_toml]") {
  CHECK(parse_support("SS", "x") == Support::Single);
  CHECK(parse_support("DS", "x") == Support::Double);
  CHECK(input_error_message([] { parse_support("ds", "c.toml:4: push.phase"); }) ==
        "c.toml:4: push.phase: 'ds' is not a phase (allowed: SS, DS)");
  CHECK(input_error_message([] { parse_support("", "here"); }) == "here: '' is not a phase (allowed: SS, DS)");
}

TEST_CASE("a step that is not a whole number is refused", "[episode_toml]") {
  CHECK_THROWS_AS(parse("[push]\nstep = 2.5\ndirection_deg = 0\nimpulse = 5\n"), dcmstress::InputError);
}

TEST_CASE("fractional counts are refused, not truncated: gait.steps = 2.7, push.step = 1.9", "[episode_toml]") {
  CHECK_THAT(input_error_message([] { parse("[gait]\nsteps = 2.7\n"); }),
             Catch::Matchers::Contains(":2: gait.steps: expected a whole number, got 2.7"));
  CHECK_THAT(input_error_message([] { parse("[push]\nstep = 1.9\ndirection_deg = 0\nimpulse = 5\n"); }),
             Catch::Matchers::Contains(":2: push.step: expected a whole number, got 1.9"));
}

TEST_CASE("the world tables: defaults, every key, ranges and integers", "[episode_toml]") {
  const EpisodeSpec d = parse("");
  CHECK(d.world_is_default());
  CHECK(d.seed == 1);
  const EpisodeSpec s =
      parse("seed = 42\n[ground]\nfriction = 0.3\nstep_height = -0.02\nstep_footstep = 5\nroughness = 0.01\n"
            "roughness_cell = 0.1\nstiffness = 1e6\ndamping = 2e3\n[obstacle]\nheight = 0.04\nfootstep = 6\n"
            "position = 0.3\ndepth = 0.03\nwidth = 0.2\n[model]\nmass_scale = 1.1\npayload_mass = 15\n"
            "payload_point = [0.1, 0, 0.2]\n[sensing]\njoint_position_noise = 0.01\njoint_velocity_noise = 0.1\n"
            "base_noise = 0.02\nbase_rate_noise = 0.2\nbase_velocity_noise = 0.05\nlatency = 0.02\n");
  CHECK(s.seed == 42);
  CHECK(s.ground.friction == 0.3);
  CHECK(s.ground.step_height == -0.02);
  CHECK(s.ground.step_footstep == 5);
  CHECK(s.ground.roughness == 0.01);
  CHECK(s.ground.roughness_cell == 0.1);
  CHECK(s.ground.stiffness == 1e6);
  CHECK(s.ground.damping == 2e3);
  CHECK(s.obstacle == Obstacle{0.04, 6, 0.3, 0.03, 0.2});
  CHECK(s.model.mass_scale == 1.1);
  CHECK(s.model.payload_mass == 15.0);
  CHECK(s.model.payload_point == Eigen::Vector3d(0.1, 0.0, 0.2));
  CHECK(s.sensing == Sensing{0.01, 0.1, 0.02, 0.2, 0.05, 0.02});
  CHECK_FALSE(s.world_is_default());
  // A table holding only defaults is today's world.
  CHECK(parse("[model]\nmass_scale = 1\n[sensing]\nlatency = 0\n").world_is_default());

  CHECK_THAT(error_of("[ground]\nfriction = -0.1\n"), Contains("e.toml:2: ground.friction"));
  CHECK_THAT(error_of("[ground]\nstep_footstep = 4.5\n"), Contains("e.toml:2: ground.step_footstep"));
  CHECK_THAT(error_of("[ground]\nstep_footstep = 1\n"), Contains("e.toml:2: ground.step_footstep"));
  CHECK_THAT(error_of("[ground]\nroughness_cell = 0.02\n"), Contains("e.toml:2: ground.roughness_cell"));
  CHECK_THAT(error_of("[obstacle]\ndepth = 0\n"), Contains("e.toml:2: obstacle.depth"));
  CHECK_THAT(error_of("[model]\npayload_point = [0, 0, 3]\n"), Contains("e.toml:2: model.payload_point"));
  CHECK_THAT(error_of("[sensing]\nlatency = 0.2\n"), Contains("e.toml:2: sensing.latency"));
  CHECK_THAT(error_of("[sensing]\nbase_noise = -1\n"), Contains("e.toml:2: sensing.base_noise"));
  CHECK_THAT(error_of("[sensing]\nlatncy = 0.01\n"),
             Contains("e.toml:2: sensing.latncy: unknown key (did you mean 'latency'?"));
  CHECK_THAT(error_of("seed = -1\n"), Contains("e.toml:1: seed"));
  CHECK_THAT(error_of("seed = 1.5\n"), Contains("e.toml:1: seed"));
}

TEST_CASE("the lip engine refuses every non-default world key, naming it", "[episode_toml]") {
  const auto refusal = [](const std::string& text) {
    const EpisodeSpec s = parse("engine = \"lip\"\n" + text);
    return input_error_message([&] { check_engine_support(s, "e.toml"); });
  };
  CHECK_NOTHROW(check_engine_support(parse("engine = \"lip\"\n[model]\nmass_scale = 1\n"), "e.toml"));
  CHECK_THAT(refusal("[ground]\nfriction = 0.5\n"),
             Contains("e.toml: ground.friction: the lip engine cannot represent it: its feet are points"));
  CHECK_THAT(refusal("[obstacle]\nheight = 0.04\n"), Contains("obstacle.height: the lip engine"));
  CHECK_THAT(refusal("[model]\npayload_mass = 5\n"), Contains("model.payload_mass: the lip engine"));
  CHECK_THAT(refusal("[sensing]\nlatency = 0.01\n"), Contains("sensing.latency: the lip engine"));
  CHECK_THAT(refusal("[sensing]\nlatency = 0.01\n"), Contains("(allowed: the default"));
}
