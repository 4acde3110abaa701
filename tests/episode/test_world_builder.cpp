// The world of an episode from its plan: a default spec is World{} and
// BodyError{}; a step has one edge per side halfway between that side's
// footprints; the obstacle lies across the swing path; the rough ground is
// a function of the seed, of the asked sd, flat under the initial soles; the
// soles see exactly ground.friction; what the plan has no room for is a
// located error naming the footsteps.

#include <catch2/catch.hpp>

#include <cmath>

#include "../input_error_message.hpp"
#include "dcmstress/episode/episode_timeline.hpp"
#include "dcmstress/test/toro.hpp"
#include "world_builder.hpp"

using Catch::Matchers::Contains;
using namespace dcmstress::episode;
using dcmstress::test::input_error_message;

namespace {

const dcmstress::robot::RobotAssets& toro() { return dcmstress::test::toro_assets(); }

dcmstress::sim::World world(const EpisodeSpec& spec) { return world_of(toro(), spec, episode_plan(toro(), spec)); }

std::string error_of(const EpisodeSpec& spec) {
  return input_error_message([&] { world(spec); });
}

/// The lowest and highest x of an axis-aligned box.
double min_x(const dcmstress::sim::WorldBox& b) { return b.X_W_box.translation().x() - b.half_size.x(); }
double max_x(const dcmstress::sim::WorldBox& b) { return b.X_W_box.translation().x() + b.half_size.x(); }
double top(const dcmstress::sim::WorldBox& b) { return b.X_W_box.translation().z() + b.half_size.z(); }

}  // namespace

TEST_CASE("a default spec builds today's world and robot", "[world_builder]") {
  const EpisodeSpec spec;
  CHECK(world(spec).is_default());
  CHECK(body_error_of(toro(), spec).is_default());
  CHECK(sim_config_of(toro(), spec).ground_friction == toro().config.sim.ground_friction);
}

TEST_CASE("a step up under footstep 4 has one edge per side, halfway between its footprints", "[world_builder]") {
  EpisodeSpec spec;
  spec.ground.step_height = 0.03;
  const auto plan = episode_plan(toro(), spec);
  const auto w = world_of(toro(), spec, plan);
  REQUIRE(w.boxes.size() == 2);
  CHECK(w.base_height == 0.0);
  const double edge_k = 0.5 * (plan[2].p_W.x() + plan[4].p_W.x());
  const double edge_other = 0.5 * (plan[3].p_W.x() + plan[5].p_W.x());
  CHECK(min_x(w.boxes[0]) == Approx(edge_k).margin(1e-12));
  CHECK(min_x(w.boxes[1]) == Approx(edge_other).margin(1e-12));
  CHECK(edge_other - edge_k == Approx(0.15).margin(1e-9));
  for (const auto& b : w.boxes) {
    CHECK(top(b) == Approx(0.03).margin(1e-12));
    CHECK_FALSE(b.obstacle);
  }
  // Footstep 4 is on the first box's side of the split line, footstep 3 on the second's.
  const double y0 = w.boxes[0].X_W_box.translation().y();
  const double y1 = w.boxes[1].X_W_box.translation().y();
  CHECK((plan[4].p_W.y() - plan[3].p_W.y()) * (y0 - y1) > 0.0);
  // Every sole clears its side's edge by 5.5 cm (TORO: 0.19 m soles, 0.30 m strides).
  CHECK(plan[4].p_W.x() - 0.095 - edge_k == Approx(0.055).margin(1e-9));
  CHECK(edge_other - (plan[3].p_W.x() + 0.095) == Approx(0.055).margin(1e-9));
}

TEST_CASE("a step down lowers the ground and keeps platforms before the edges", "[world_builder]") {
  EpisodeSpec spec;
  spec.ground.step_height = -0.02;
  const auto plan = episode_plan(toro(), spec);
  const auto w = world_of(toro(), spec, plan);
  CHECK(w.base_height == -0.02);
  REQUIRE(w.boxes.size() == 2);
  CHECK(max_x(w.boxes[0]) == Approx(0.5 * (plan[2].p_W.x() + plan[4].p_W.x())).margin(1e-12));
  CHECK(top(w.boxes[0]) == Approx(0.0).margin(1e-12));
}

TEST_CASE("a step the plan has no room for is refused, naming the footsteps", "[world_builder]") {
  EpisodeSpec spec;
  spec.ground.step_height = 0.03;
  spec.ground.step_footstep = 2;
  CHECK_THAT(
      error_of(spec),
      Contains(
          "ground.step_footstep: footstep 2: the stride from footstep 0 to 2 is 0.15 m along the walk, too short for an edge between them (allowed: at least 0.21 m"));
  const std::size_t n = episode_plan(toro(), spec).size();
  spec.ground.step_footstep = n - 1;
  CHECK_THAT(error_of(spec), Contains("ground.step_footstep: footstep " + std::to_string(n - 1) +
                                      " has no footsteps on both sides of it in this walk (allowed: footsteps 2 to " +
                                      std::to_string(n - 2) + ")"));
  spec.ground.step_footstep = 4;
  spec.gait.turn = 0.1;
  CHECK_THAT(error_of(spec), Contains("gait.turn_deg = 0"));
  spec.gait.turn = 0.0;
  spec.ground.roughness = 0.01;
  CHECK_THAT(error_of(spec), Contains("ground.roughness: a step on rough ground"));
}

TEST_CASE("the obstacle lies across the swing path to its footstep", "[world_builder]") {
  EpisodeSpec spec;
  spec.obstacle.height = 0.04;
  spec.obstacle.position = 0.4;
  const auto plan = episode_plan(toro(), spec);
  const auto w = world_of(toro(), spec, plan);
  REQUIRE(w.boxes.size() == 1);
  const auto& b = w.boxes[0];
  CHECK(b.obstacle);
  const Eigen::Vector3d expected = plan[2].p_W + 0.4 * (plan[4].p_W - plan[2].p_W);
  CHECK(b.X_W_box.translation().head<2>().isApprox(expected.head<2>(), 1e-12));
  CHECK(top(b) == Approx(0.04).margin(1e-12));
  CHECK(b.half_size.x() == Approx(0.01));
  CHECK(b.half_size.y() == Approx(0.075));
  spec.obstacle.width = 0.4;
  CHECK_THAT(error_of(spec), Contains("of the stance sole on footstep 3"));
  spec.obstacle.width = 0.15;
  spec.obstacle.footstep = plan.size();
  CHECK_THAT(error_of(spec), Contains("obstacle.footstep: footstep " + std::to_string(plan.size()) +
                                      " is not a landing of this walk (allowed: footsteps 2 to " +
                                      std::to_string(plan.size() - 1) + ")"));
}

TEST_CASE("the rough ground: the seed's heights, the asked sd, flat under the initial soles", "[world_builder]") {
  EpisodeSpec spec;
  spec.gait.steps = 200;
  spec.ground.roughness = 0.01;
  const auto plan = episode_plan(toro(), spec);
  const auto a = world_of(toro(), spec, plan);
  REQUIRE(a.height_field);
  const auto& f = *a.height_field;
  CHECK(f.heights.size() == static_cast<std::size_t>(f.nx) * static_cast<std::size_t>(f.ny));
  CHECK(f.heights.size() > 10000);
  CHECK(world_of(toro(), spec, plan).height_field->heights == f.heights);
  spec.seed = 2;
  CHECK(world_of(toro(), spec, plan).height_field->heights != f.heights);
  double sum = 0.0, sum2 = 0.0;
  for (const double h : f.heights) {
    CHECK(h == static_cast<double>(static_cast<float>(h)));
    sum += h;
    sum2 += h * h;
  }
  const double n = static_cast<double>(f.heights.size());
  const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  CHECK(sd == Approx(0.01).epsilon(0.03));
  // The vertex nearest the first initial sole's centre is zero.
  const Eigen::Vector2d rel = (plan[0].p_W.head<2>() - f.p_W_center) / f.cell;
  const long i = std::lround(rel.x() + 0.5 * (f.nx - 1));
  const long j = std::lround(rel.y() + 0.5 * (f.ny - 1));
  CHECK(f.heights[static_cast<std::size_t>(j * f.nx + i)] == 0.0);
}

TEST_CASE("the soles see exactly ground.friction; compliance and payload", "[world_builder]") {
  EpisodeSpec spec;
  spec.ground.friction = 0.1;
  const auto config = sim_config_of(toro(), spec);
  CHECK(config.foot_friction * config.ground_friction == Approx(0.1).epsilon(1e-15));
  spec.ground.stiffness = 1e6;
  REQUIRE(world(spec).compliance);
  CHECK(world(spec).compliance->damping == 1e4);
  spec.ground.stiffness.reset();
  spec.ground.damping = 100.0;
  CHECK_THAT(error_of(spec), Contains("ground.damping: a rigid ground has no damping"));
  spec.model.payload_mass = 15.0;
  spec.model.payload_point = Eigen::Vector3d(0.1, 0.0, 0.2);
  const auto error = body_error_of(toro(), spec);
  CHECK(error.payload_link == toro().config.torso_link);
  CHECK(error.p_link_payload == spec.model.payload_point);
}
