#pragma once
/// @file
/// The simulated world and robot of an episode: its [ground], [obstacle] and [model] tables
/// turned into the engine-neutral sim::World and sim::BodyError, placed from the episode's
/// footstep plan (docs/file-formats.md, "Episode files"). The controller keeps the nominal
/// plan, model and ground: it does not know any of this.

#include "dcmstress/dcm/footstep_plan.hpp"
#include "dcmstress/episode/episode_spec.hpp"
#include "dcmstress/robot/robot_assets.hpp"
#include "dcmstress/sim/sim_config.hpp"
#include "dcmstress/sim/world.hpp"

namespace dcmstress::episode {

/// m, the least clearance between a step edge and either sole beside it, along the walk.
inline constexpr double kEdgeClearance = 0.01;
/// m, the least clearance between an obstacle and the stance sole beside its swing path.
inline constexpr double kObstacleClearance = 0.01;
/// m, how far the rough ground reaches beyond every footprint of the plan.
inline constexpr double kRoughMargin = 0.5;
/// The most vertices of the rough ground.
inline constexpr long kMaxRoughVertices = 1'000'000;

/// The world of `spec` around `plan` (the episode's nominal footsteps): a step up or down
/// whose edges lie halfway between the footprints of each side (one edge per side), an
/// obstacle box across the swing path to its footstep, a rough height field (flat under the
/// initial soles) drawn from the episode's seed, a compliant ground. A spec with the default
/// [ground] and [obstacle] gives World{}.
/// @throws dcmstress::InputError naming the key and the footsteps when the plan has no room
///   for what is asked (a turning walk, a footstep outside the walk, strides shorter than a
///   sole, an obstacle beside the stance sole, a step on rough ground, damping without stiffness).
sim::World world_of(const robot::RobotAssets& robot, const EpisodeSpec& spec, const dcm::FootstepPlan& plan);

/// The simulated robot's error: model.mass_scale and the payload on the torso link.
sim::BodyError body_error_of(const robot::RobotAssets& robot, const EpisodeSpec& spec);

/// The robot's simulator settings with the ground's friction coefficient set so that a sole
/// on the ground sees exactly ground.friction (both engines multiply the two coefficients).
/// @throws dcmstress::InputError when the robot's soles have no friction to scale.
sim::SimConfig sim_config_of(const robot::RobotAssets& robot, const EpisodeSpec& spec);

}  // namespace dcmstress::episode
