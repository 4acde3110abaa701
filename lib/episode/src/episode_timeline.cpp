#include "dcmstress/episode/episode_timeline.hpp"

#include <sstream>
#include <string>
#include <string_view>

#include "dcmstress/control/angles.hpp"
#include "dcmstress/control/gait.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/model/data.hpp"
#include "dcmstress/model/kinematics.hpp"
#include "dcmstress/model/update.hpp"
#include "dcmstress/robot/robot_model.hpp"

namespace dcmstress::episode {
namespace {

constexpr std::size_t kSpareFootsteps = 4;

/// Walk time of a phase instant; throws if the plan has no such instant.
double walk_time(const dcm::Timing& timing, std::size_t footsteps, const PhaseTime& at, const char* what) {
  const bool single = at.support == dcm::Support::Single;
  const std::size_t last_step = footsteps - 2;
  if ((single && (at.step < 1 || at.step > last_step)) || at.step > last_step) {
    std::ostringstream msg;
    msg << what << ": step " << at.step << " does not exist in this walk: its " << (single ? "single" : "double")
        << " supports are steps " << (single ? 1 : 0) << " to " << last_step;
    throw InputError(msg.str());
  }
  const double duration = dcm::phase_duration(timing, at.support);
  if (!(at.offset >= 0.0 && at.offset < duration)) {
    std::ostringstream msg;
    msg << what << ": " << at.offset << " s into the phase is outside [0, " << duration << ") s";
    throw InputError(msg.str());
  }
  return dcm::phase_start_time(timing, at.step, at.support) + at.offset;
}

}  // namespace

dcm::FootstepPlan episode_plan(const robot::RobotAssets& robot, const EpisodeSpec& spec) {
  model::Data data(robot.model);
  model::update(robot.model, data, robot.q_nominal, Eigen::VectorXd::Zero(robot.model.nv()));
  const auto foot = [&](std::string_view frame, dcm::Side side) {
    const Eigen::Isometry3d X = model::frame_pose(robot.model, data, *robot.model.find_frame(frame));
    return dcm::Footstep{X.translation(), control::yaw_of(X.linear()), side};
  };
  control::GaitSpec gait = spec.gait;
  gait.step_width = spec.step_width.value_or(robot.config.stance.step_width);
  return control::plan_gait(gait, foot(robot::kLeftSoleFrame, dcm::Side::Left),
                            foot(robot::kRightSoleFrame, dcm::Side::Right), kSpareFootsteps);
}

EpisodeTimeline episode_timeline(const EpisodeSpec& spec, std::size_t footsteps) {
  const dcm::Timing timing{spec.t_ss, spec.t_ds, 1.0};
  EpisodeTimeline tl;
  tl.walk_start = spec.stand_time;
  tl.walk_end = spec.stand_time + dcm::walk_duration(timing, footsteps);
  if (spec.push) {
    const double t = spec.stand_time + walk_time(timing, footsteps, spec.push->force.at, "push.at");
    tl.push = std::make_pair(t, t + spec.push->force.duration);
  }
  if (spec.swing_disturbance) {
    const PhaseTime& at = spec.swing_disturbance->force.at;
    if (at.support != dcm::Support::Single) throw InputError("swing_disturbance.at: must be a single support (SS)");
    const double t = spec.stand_time + walk_time(timing, footsteps, at, "swing_disturbance.at");
    tl.disturbance = std::make_pair(t, t + spec.swing_disturbance->force.duration);
  }
  return tl;
}

}  // namespace dcmstress::episode
