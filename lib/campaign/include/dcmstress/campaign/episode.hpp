#pragma once
/// @file
/// Runs one episode: a fresh Bullet world, the walking controller at 1 kHz,
/// the perturbations of the spec, fall detection, and the outcome.
///
/// Outcome rules: `fell` as soon as the simulator detects a fall (a link other
/// than a foot touches the ground, the pelvis is too low, or the CoM is too
/// far outside the support); `error` when the controller or the simulator
/// throws or the state or the torques stop being finite; otherwise, at the
/// judgement time (Termination), `recovered` if the DCM has stayed within
/// dcm_error_bound of the planned DCM (the plan as updated at touchdowns) for
/// the last hold_time, else `fell` with reason `dcm_error`. The judgement time
/// is settle_time after the end of the walk, or after the last perturbation
/// when walk_to_end is false, and at most max_time (reason `max_time`).

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "dcmstress/campaign/episode_spec.hpp"
#include "dcmstress/campaign/robot_assets.hpp"
#include "dcmstress/control/angles.hpp"
#include "dcmstress/control/walking_controller.hpp"
#include "dcmstress/sim/robot_state.hpp"

namespace dcmstress::campaign {

enum class Outcome { Recovered, Fell, Error };

std::string_view to_string(Outcome outcome) noexcept;

/// A touchdown: where the swing foot was sent and where it landed.
struct TouchdownRecord {
  std::size_t footstep = 0;
  double t = 0.0;                                        ///< s, episode time
  Eigen::Vector3d p_W_target = Eigen::Vector3d::Zero();  ///< m
  Eigen::Vector3d p_W_landed = Eigen::Vector3d::Zero();  ///< m
  double yaw_target = 0.0;                               ///< rad
  double yaw_landed = 0.0;                               ///< rad
  double error() const { return (p_W_landed - p_W_target).head<2>().norm(); }  ///< m, in xy
  double yaw_error() const { return std::abs(control::wrap_angle(yaw_landed - yaw_target)); }  ///< rad
};

struct EpisodeResult {
  Outcome outcome = Outcome::Error;
  std::string reason;                 ///< fall reason, "walk_completed", "settled", "max_time", "dcm_error"
                                      ///< or the error
  std::optional<double> fall_time;    ///< s, episode time of the fall
  double end_time = 0.0;              ///< s, episode time at which the episode ended
  int steps_completed = 0;            ///< touchdowns
  double max_dcm_error = 0.0;         ///< m, max |xi - xi_ref| in xy (what the DCM law sees)
  double rms_dcm_error = 0.0;         ///< m, RMS of the same over the walk
  double max_step_adjustment = 0.0;   ///< m, max |dp| after clamping
  std::vector<TouchdownRecord> touchdowns;
  /// m, with a swing-foot disturbance: where the disturbed foot landed minus
  /// where it was sent, along the target's heading (< 0: short); none without
  /// a disturbance or when the robot fell before that touchdown.
  std::optional<double> swing_touchdown_error_x;
};

/// Episode-time instants of the spec, for plots and checks.
struct EpisodeTimeline {
  double walk_start = 0.0;  ///< s, episode time of walk time 0
  double walk_end = 0.0;    ///< s, when the rest phase begins
  std::optional<std::pair<double, double>> push;         ///< s, window
  std::optional<std::pair<double, double>> disturbance;  ///< s, window
};

/// One tick seen from outside, for time series.
struct TickRecord {
  double t = 0.0;                         ///< s, episode time
  const control::TickLog* control = nullptr;
  const sim::RobotState* state = nullptr;
  bool push_active = false;
  bool disturbance_active = false;
};

class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  virtual void on_start(const EpisodeTimeline&) {}
  virtual void on_tick(const TickRecord& record) = 0;
};

/// The footstep plan of the spec, from the feet of the robot's nominal stance.
dcm::FootstepPlan episode_plan(const RobotAssets& robot, const EpisodeSpec& spec);

/// The timeline of a spec (no simulation).
EpisodeTimeline episode_timeline(const EpisodeSpec& spec, std::size_t footsteps);

/// Runs the episode. Never throws for what happens inside the episode (that is
/// outcome `error`); throws dcmstress::InputError for a spec that cannot run
/// (e.g. a push on an unknown link, a perturbation after the walk).
EpisodeResult run_episode(const RobotAssets& robot, const EpisodeSpec& spec, EpisodeObserver* observer = nullptr);

}  // namespace dcmstress::campaign
