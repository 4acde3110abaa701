#pragma once
/// @file
/// What an episode ends with: its outcome, the reason, and its metrics.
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

#include "dcmstress/control/angles.hpp"
#include "dcmstress/control/whole_body_kind.hpp"

namespace dcmstress::episode {

enum class Outcome { Recovered, Fell, Error };

std::string_view to_string(Outcome outcome) noexcept;
/// The outcome `text` names (as to_string writes it), or nothing.
std::optional<Outcome> outcome_from_string(std::string_view text) noexcept;

/// A touchdown: where the swing foot was sent and where it landed.
struct TouchdownRecord {
  std::size_t footstep = 0;
  double t = 0.0;                                                                              ///< s, episode time
  Eigen::Vector3d p_W_target = Eigen::Vector3d::Zero();                                        ///< m
  Eigen::Vector3d p_W_landed = Eigen::Vector3d::Zero();                                        ///< m
  double yaw_target = 0.0;                                                                     ///< rad
  double yaw_landed = 0.0;                                                                     ///< rad
  double error() const { return (p_W_landed - p_W_target).head<2>().norm(); }                  ///< m, in xy
  double yaw_error() const { return std::abs(control::wrap_angle(yaw_landed - yaw_target)); }  ///< rad
};

/// m: a footstep the stepping strategy moved farther than this is a recovery step.
inline constexpr double kRecoveryStepAdjustment = 0.01;
/// The CoP margin: a foot is in the support polygon when its normal force is
/// at least kContactWeightFraction of the robot's weight, and a tick counts
/// when the feet bear at least kLoadedWeightFraction of it.
inline constexpr double kContactWeightFraction = 0.01;
inline constexpr double kLoadedWeightFraction = 0.1;

/// Performance indicators of an episode; those a reduced-model engine cannot
/// give (joint torques and work, torso tilt, CoP margin) are none there.
struct Indicators {
  /// s, with a perturbation and outcome recovered: from the start of the
  /// first perturbation until |xi - xi_plan| came back under the judgement's
  /// bound for good (0 if it never left it).
  std::optional<double> time_to_recover;
  /// Touchdowns of footsteps the stepping strategy had moved by more than
  /// kRecoveryStepAdjustment (at some tick since the touchdown before).
  int recovery_steps = 0;
  /// The largest |commanded joint torque| / its effort limit over the
  /// episode (> 1: the simulator clamped it).
  std::optional<double> peak_torque_fraction;
  /// J, the mechanical work of the joints: the integral of sum |tau qdot|
  /// over the episode, with the applied (clamped) torques.
  std::optional<double> joint_work;
  /// rad, the largest angle between the torso's z axis and the vertical.
  std::optional<double> max_torso_tilt;
  /// m, the smallest distance of the centre of pressure of the whole ground
  /// reaction to the nearest edge of the support polygon (the convex hull of
  /// the sole polygons in contact; < 0: outside); none if the feet never
  /// bore the load for it.
  std::optional<double> min_cop_margin;
  /// m, only with a non-default [ground], [obstacle], [model] or [sensing]:
  /// the largest xy travel of a sole since its normal force passed
  /// kLoadedWeightFraction of the weight, while it stayed above.
  std::optional<double> max_foot_slip;
  /// s, only with a non-default world table and a disturbed footstep (as for
  /// swing_touchdown_error_x): its scheduled touchdown minus the first tick its
  /// foot bore the controller's touchdown force (> 0: early).
  std::optional<double> touchdown_advance;
};

struct EpisodeResult {
  Outcome outcome = Outcome::Error;
  std::string reason;                ///< fall reason, "walk_completed", "settled", "max_time", "dcm_error"
                                     ///< or the error
  std::optional<double> fall_time;   ///< s, episode time of the fall
  double end_time = 0.0;             ///< s, episode time at which the episode ended
  int steps_completed = 0;           ///< touchdowns
  double max_dcm_error = 0.0;        ///< m, max |xi - xi_ref| in xy (what the DCM law sees)
  double rms_dcm_error = 0.0;        ///< m, RMS of the same over the walk
  double max_step_adjustment = 0.0;  ///< m, max |dp| after clamping
  std::vector<TouchdownRecord> touchdowns;
  /// m, with a swing-foot disturbance, an obstacle or a step: where the foot
  /// landing on the disturbed footstep (the disturbance's, else the obstacle's,
  /// else the step's) landed minus where it was sent, along the target's
  /// heading (< 0: short); none without any or when the robot fell before that
  /// touchdown.
  std::optional<double> swing_touchdown_error_x;
  Indicators indicators;
  control::WholeBodyKind controller = control::WholeBodyKind::InverseDynamics;  ///< the one that ran
};

}  // namespace dcmstress::episode
