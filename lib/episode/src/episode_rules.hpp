#pragma once
/// @file
/// The rules every engine's episode runner shares: the world-frame impulse of
/// a perturbation, its checks, the judgement time and the swing touchdown
/// error (episode_result.hpp states the outcome rules).

#include <optional>

#include <Eigen/Core>

#include "dcmstress/dcm/footstep_plan.hpp"
#include "dcmstress/dcm/timing.hpp"
#include "dcmstress/episode/episode_result.hpp"
#include "dcmstress/episode/episode_spec.hpp"
#include "dcmstress/episode/episode_timeline.hpp"
#include "dcmstress/episode/run_episode.hpp"
#include "dcmstress/robot/robot_assets.hpp"
#include "dcmstress/sim/fall.hpp"

namespace dcmstress::episode {

/// The gait timing of the spec with the robot's CoM height.
dcm::Timing timing_of(const robot::RobotAssets& robot, const EpisodeSpec& spec);

/// N s, the impulse of a perturbation in the world frame, from its direction
/// in the heading frame of the walk at walk time t_walk.
Eigen::Vector3d impulse_W(const Perturbation& p, const dcm::FootstepPlan& plan, const dcm::Timing& timing,
                          double t_walk);

/// @throws dcmstress::InputError unless impulse and duration are > 0 and the
/// direction finite; `what` names the perturbation.
void check_perturbation(const Perturbation& p, const char* what);

struct Judgement {
  double t = 0.0;  ///< s, episode time of the judgement
  const char* reason = "walk_completed";
};

/// When the episode is judged and the reason a recovery will be given;
/// last_perturbation_end < 0: no perturbation.
Judgement judgement(const EpisodeSpec& spec, const EpisodeTimeline& timeline, double last_perturbation_end);

/// m, with a swing disturbance, an obstacle or a step: the landing error of the
/// foot landing on perturbed_footstep() along its target's heading
/// (EpisodeResult::swing_touchdown_error_x).
std::optional<double> swing_touchdown_error_x(const EpisodeSpec& spec, const EpisodeResult& result);

/// The footstep a perturbation of the swing lands on: the swing disturbance's
/// (the single support of step i lands on footstep i + 1), else the obstacle's,
/// else the first footstep on a step's new level; none without any.
std::optional<std::size_t> perturbed_footstep(const EpisodeSpec& spec) noexcept;

/// What an observer is told of the tick at episode time t.
TickRecord tick_record(double t, const control::TickLog& log, const sim::RobotState& state,
                       const EpisodeTimeline& timeline);

/// The result of an episode that ended in `fall`: outcome fell, the reason
/// (with the touching link, if any), fall and end time.
void record_fall(const sim::Fall& fall, EpisodeResult& result);

}  // namespace dcmstress::episode
