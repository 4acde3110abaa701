#include "episode_rules.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "dcmstress/control/walking_controller.hpp"
#include "dcmstress/input_error.hpp"

namespace dcmstress::episode {

dcm::Timing timing_of(const robot::RobotAssets& robot, const EpisodeSpec& spec) {
  return dcm::Timing{spec.t_ss, spec.t_ds, robot.config.stance.com_height};
}

Eigen::Vector3d impulse_W(const Perturbation& p, const dcm::FootstepPlan& plan, const dcm::Timing& timing,
                          double t_walk) {
  const double heading = control::heading_at(plan, dcm::find_phase(timing, plan.size(), t_walk), timing);
  const double a = heading + p.direction_deg * std::numbers::pi / 180.0;
  return p.impulse * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
}

void check_perturbation(const Perturbation& p, const char* what) {
  if (!(p.impulse > 0.0) || !(p.duration > 0.0) || !std::isfinite(p.direction_deg)) {
    throw InputError(std::string(what) + ": impulse and duration must be > 0 and the direction finite");
  }
}

Judgement judgement(const EpisodeSpec& spec, const EpisodeTimeline& timeline, double last_perturbation_end) {
  Judgement j{timeline.walk_end + spec.termination.settle_time, "walk_completed"};
  if (last_perturbation_end >= 0.0 && !spec.termination.walk_to_end)
    j = {last_perturbation_end + spec.termination.settle_time, "settled"};
  if (j.t > spec.termination.max_time) j = {spec.termination.max_time, "max_time"};
  return j;
}

std::optional<double> swing_touchdown_error_x(const EpisodeSpec& spec, const EpisodeResult& result) {
  const std::optional<std::size_t> perturbed = perturbed_footstep(spec);
  if (!perturbed) return std::nullopt;
  const std::size_t landed = *perturbed;
  std::optional<double> error;
  for (const TouchdownRecord& td : result.touchdowns) {
    if (td.footstep != landed) continue;
    const Eigen::Vector2d heading(std::cos(td.yaw_target), std::sin(td.yaw_target));
    error = heading.dot((td.p_W_landed - td.p_W_target).head<2>());
  }
  return error;
}

std::optional<std::size_t> perturbed_footstep(const EpisodeSpec& spec) noexcept {
  if (spec.swing_disturbance) return spec.swing_disturbance->force.at.step + 1;
  if (spec.obstacle.height != 0.0) return spec.obstacle.footstep;
  if (spec.ground.step_height != 0.0) return spec.ground.step_footstep;
  return std::nullopt;
}

TickRecord tick_record(double t, const control::TickLog& log, const sim::RobotState& state,
                       const EpisodeTimeline& timeline) {
  TickRecord record;
  record.t = t;
  record.control = &log;
  record.state = &state;
  record.push_active = timeline.push && t >= timeline.push->first && t < timeline.push->second;
  record.disturbance_active =
      timeline.disturbance && t >= timeline.disturbance->first && t < timeline.disturbance->second;
  return record;
}

void record_fall(const sim::Fall& fall, EpisodeResult& result) {
  result.outcome = Outcome::Fell;
  result.reason = std::string(sim::to_string(fall.reason));
  if (!fall.link.empty()) result.reason += ":" + fall.link;
  result.fall_time = fall.t;
  result.end_time = fall.t;
}

}  // namespace dcmstress::episode
