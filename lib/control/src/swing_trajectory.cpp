#include "dcmstress/control/swing_trajectory.hpp"

#include <algorithm>

#include "dcmstress/control/angles.hpp"

namespace dcmstress::control {
namespace {

/// Minimum-jerk blend 10 s^3 - 15 s^4 + 6 s^5 and its first two derivatives in s.
struct Blend {
  double b, db, ddb;
};
Blend min_jerk(double s) {
  const double s2 = s * s, s3 = s2 * s;
  return {s3 * (10.0 - 15.0 * s + 6.0 * s2), 30.0 * s2 * (1.0 - s) * (1.0 - s), 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s)};
}

/// 64 s^3 (1 - s)^3 (peak 1 at s = 1/2) and its first two derivatives in s.
Blend bump(double s) {
  const double u = 1.0 - s;
  return {64.0 * s * s * s * u * u * u, 192.0 * s * s * u * u * (1.0 - 2.0 * s),
          384.0 * s * u * (5.0 * s * s - 5.0 * s + 1.0)};
}

}  // namespace

void SwingTrajectory::start(const Eigen::Vector3d& p_W_liftoff, double yaw_liftoff, const Eigen::Vector3d& p_W_target,
                            double duration) {
  duration_ = duration;
  segment_start_ = 0.0;
  target_xy_ = p_W_target.head<2>();
  Sample<2> from, to;
  from.p = p_W_liftoff.head<2>();
  to.p = target_xy_;
  xy_ = Quintic<2>(from, to, duration);
  z_liftoff_ = p_W_liftoff.z();
  yaw_liftoff_ = yaw_liftoff;
}

SwingReference SwingTrajectory::update(double t, const Eigen::Vector3d& p_W_target, double yaw_target) {
  const double late = std::max(0.0, t - duration_);
  t = std::clamp(t, 0.0, duration_);
  const double remaining = duration_ - t;
  if (remaining > config_.freeze_time && (p_W_target.head<2>() - target_xy_).norm() > 1e-12) {
    Sample<2> from = xy_(t - segment_start_);
    Sample<2> to;
    to.p = p_W_target.head<2>();
    xy_ = Quintic<2>(from, to, remaining);
    segment_start_ = t;
    target_xy_ = to.p;
  }

  SwingReference ref;
  const Sample<2> xy = xy_(t - segment_start_);
  ref.p_W.head<2>() = xy.p;
  ref.v_W.head<2>() = xy.v;
  ref.a_W.head<2>() = xy.a;

  const double T = duration_, s = t / T;
  const Blend b = min_jerk(s), h = bump(s);
  const double dz = p_W_target.z() - config_.touchdown_depth - z_liftoff_;
  ref.p_W.z() = z_liftoff_ + dz * b.b + config_.apex_height * h.b;
  ref.v_W.z() = (dz * b.db + config_.apex_height * h.db) / T;
  ref.a_W.z() = (dz * b.ddb + config_.apex_height * h.ddb) / (T * T);
  if (late > 0.0) {
    ref.p_W.z() -= config_.search_speed * late;
    ref.v_W.z() = -config_.search_speed;
  }

  const double dyaw = wrap_angle(yaw_target - yaw_liftoff_);
  ref.yaw = yaw_liftoff_ + dyaw * b.b;
  ref.yaw_rate = dyaw * b.db / T;
  ref.yaw_acc = dyaw * b.ddb / (T * T);
  return ref;
}

}  // namespace dcmstress::control
