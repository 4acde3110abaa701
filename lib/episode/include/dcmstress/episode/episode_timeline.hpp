#pragma once
/// @file
/// When things happen in an episode: the walk and the perturbation windows
/// in episode time, and the footstep plan of the spec on its robot.

#include <cstddef>
#include <optional>
#include <utility>

#include "dcmstress/dcm/footstep_plan.hpp"
#include "dcmstress/episode/episode_spec.hpp"
#include "dcmstress/robot/robot_assets.hpp"

namespace dcmstress::episode {

/// Episode-time instants of the spec, for plots and checks.
struct EpisodeTimeline {
  double walk_start = 0.0;                               ///< s, episode time of walk time 0
  double walk_end = 0.0;                                 ///< s, when the rest phase begins
  std::optional<std::pair<double, double>> push;         ///< s, window
  std::optional<std::pair<double, double>> disturbance;  ///< s, window
};

/// The footstep plan of the spec, from the feet of the robot's nominal stance.
dcm::FootstepPlan episode_plan(const robot::RobotAssets& robot, const EpisodeSpec& spec);

/// The timeline of a spec (no simulation).
EpisodeTimeline episode_timeline(const EpisodeSpec& spec, std::size_t footsteps);

}  // namespace dcmstress::episode
