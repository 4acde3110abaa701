#pragma once
/// @file
/// Swing-foot reference from lift-off to a target that may move during the
/// swing (push recovery adjusts it every tick).
///
/// Horizontal (x, y): a quintic from the lift-off point to the target with zero
/// velocity and acceleration at both ends. Whenever the target moves, the
/// remaining part is re-planned as a new quintic from the current reference
/// state (position, velocity, acceleration), so the reference stays C2; a
/// target that does not move reproduces the original quintic exactly. In the
/// last `freeze_time` of the swing the target is no longer followed, since a
/// re-plan over a few milliseconds would need unbounded accelerations.
/// Vertical (z): a minimum-jerk blend from lift-off height to the target height
/// minus `touchdown_depth`, plus a bump of height `apex_height` at mid-swing
/// (64 s^3 (1 - s)^3, zero velocity and acceleration at both ends).
/// Yaw: a minimum-jerk blend from lift-off yaw to target yaw.
/// Late touchdown: past the swing duration the reference holds x, y and yaw
/// and keeps descending at `search_speed`, so that a foot still in the air
/// (a soft swing leg, a disturbance, lower ground) is pressed down until its
/// contact force confirms the touchdown, instead of hovering at the end point.

#include <Eigen/Core>

#include "dcmstress/control/quintic.hpp"

namespace dcmstress::control {

struct SwingConfig {
  double apex_height = 0.06;       ///< m, foot lift at mid-swing above the straight blend
  double touchdown_depth = 0.005;  ///< m, the reference ends this far below the target so
                                   ///< that contact is made even with tracking errors
  double freeze_time = 0.05;       ///< s before the end of the swing after which a moving
                                   ///< target is no longer followed
  double search_speed = 0.2;       ///< m/s, descent of the reference after the swing duration
};

/// The swing-foot reference at one instant (world frame).
struct SwingReference {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< m, sole centre
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  ///< m/s
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();  ///< m/s^2
  double yaw = 0.0;                               ///< rad
  double yaw_rate = 0.0;                          ///< rad/s
  double yaw_acc = 0.0;                           ///< rad/s^2
};

class SwingTrajectory {
 public:
  explicit SwingTrajectory(const SwingConfig& config = {}) : config_(config) {}

  /// Begins a swing of `duration` seconds from the lift-off sole pose.
  void start(const Eigen::Vector3d& p_W_liftoff, double yaw_liftoff, const Eigen::Vector3d& p_W_target,
             double duration);

  /// The reference at local swing time t >= 0 for the current target; a moved
  /// target is re-planned from the reference state at this t. For t > duration:
  /// the end point, lowered by search_speed (t - duration). Allocation-free.
  SwingReference update(double t, const Eigen::Vector3d& p_W_target, double yaw_target);

  /// The horizontal target the reference currently heads for.
  const Eigen::Vector2d& target_xy() const { return target_xy_; }
  double duration() const { return duration_; }

 private:
  SwingConfig config_;
  double duration_ = 0.0;
  double segment_start_ = 0.0;  ///< s, local time at which `xy_` begins
  Quintic<2> xy_;
  Eigen::Vector2d target_xy_ = Eigen::Vector2d::Zero();
  double z_liftoff_ = 0.0;
  double yaw_liftoff_ = 0.0;
};

}  // namespace dcmstress::control
