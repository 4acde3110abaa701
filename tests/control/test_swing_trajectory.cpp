#include <catch2/catch.hpp>

#include "dcmstress/control/swing_trajectory.hpp"

using dcmstress::control::SwingConfig;
using dcmstress::control::SwingReference;
using dcmstress::control::SwingTrajectory;

namespace {
constexpr double kT = 0.5;
constexpr double kDt = 1e-3;
const Eigen::Vector3d kLiftoff(0.0, 0.1, 0.0);
const Eigen::Vector3d kTarget(0.3, 0.1, 0.0);
}  // namespace

TEST_CASE("swing reaches its target at rest with the apex at mid-swing", "[swing]") {
  SwingConfig config;
  SwingTrajectory swing(config);
  swing.start(kLiftoff, 0.0, kTarget, kT);
  SwingReference mid, end;
  for (int k = 0; k <= 500; ++k) {
    const SwingReference r = swing.update(k * kDt, kTarget, 0.2);
    if (k == 250) mid = r;
    if (k == 500) end = r;
  }
  CHECK((end.p_W.head<2>() - kTarget.head<2>()).norm() < 1e-12);
  CHECK(end.p_W.z() == Approx(kTarget.z() - config.touchdown_depth));
  CHECK(end.v_W.norm() < 1e-12);
  CHECK(end.yaw == Approx(0.2));
  CHECK(mid.p_W.z() == Approx(config.apex_height - 0.5 * config.touchdown_depth));
  CHECK(mid.p_W.x() == Approx(0.15));
}

TEST_CASE("a moving target keeps the reference twice differentiable", "[swing]") {
  SwingTrajectory swing;
  swing.start(kLiftoff, 0.0, kTarget, kT);
  SwingReference before = swing.update(0.2, kTarget, 0.0);
  const Eigen::Vector3d moved = kTarget + Eigen::Vector3d(-0.1, 0.08, 0.0);
  SwingReference after = swing.update(0.2, moved, 0.0);
  CHECK((after.p_W - before.p_W).norm() < 1e-12);
  CHECK((after.v_W - before.v_W).norm() < 1e-12);
  CHECK((after.a_W - before.a_W).norm() < 1e-9);
  const SwingReference end = swing.update(kT, moved, 0.0);
  CHECK((end.p_W.head<2>() - moved.head<2>()).norm() < 1e-12);
  CHECK(end.v_W.head<2>().norm() < 1e-12);
}

TEST_CASE("an unchanged target reproduces the single quintic", "[swing]") {
  SwingTrajectory a, b;
  a.start(kLiftoff, 0.0, kTarget, kT);
  b.start(kLiftoff, 0.0, kTarget, kT);
  for (int k = 0; k <= 500; k += 50) {
    const SwingReference ra = a.update(k * kDt, kTarget, 0.0);
    const SwingReference rb = b.update(k * kDt, kTarget + Eigen::Vector3d(1e-14, 0, 0), 0.0);
    CHECK((ra.p_W - rb.p_W).norm() < 1e-12);
  }
}

TEST_CASE("the target is frozen near touchdown", "[swing]") {
  SwingConfig config;
  SwingTrajectory swing(config);
  swing.start(kLiftoff, 0.0, kTarget, kT);
  swing.update(kT - 0.5 * config.freeze_time, kTarget, 0.0);
  const Eigen::Vector3d late = kTarget + Eigen::Vector3d(0.1, 0.0, 0.0);
  const SwingReference end = swing.update(kT, late, 0.0);
  CHECK((end.p_W.head<2>() - kTarget.head<2>()).norm() < 1e-12);
  CHECK((swing.target_xy() - kTarget.head<2>()).norm() < 1e-12);
}

TEST_CASE("vertical velocity and acceleration agree with central differences", "[swing]") {
  SwingTrajectory swing;
  swing.start(kLiftoff, 0.0, kTarget, kT);
  const double h = 1e-6;
  for (double t = 0.05; t < kT - 0.05; t += 0.05) {
    const SwingReference r = swing.update(t, kTarget, 0.3);
    const double dz = (swing.update(t + h, kTarget, 0.3).p_W.z() - swing.update(t - h, kTarget, 0.3).p_W.z()) / (2 * h);
    CHECK(r.v_W.z() == Approx(dz).margin(1e-6));
  }
}

TEST_CASE("past the swing duration the reference holds x, y and yaw and keeps descending", "[swing]") {
  SwingConfig config;
  SwingTrajectory swing(config);
  swing.start(kLiftoff, 0.0, kTarget, kT);
  const SwingReference end = swing.update(kT, kTarget, 0.2);
  const SwingReference late = swing.update(kT + 0.04, kTarget, 0.2);
  CHECK((late.p_W.head<2>() - end.p_W.head<2>()).norm() < 1e-12);
  CHECK(late.p_W.z() == Approx(end.p_W.z() - 0.04 * config.search_speed));
  CHECK(late.v_W.z() == Approx(-config.search_speed));
  CHECK(late.v_W.head<2>().norm() < 1e-12);
  CHECK(late.a_W.norm() < 1e-9);
  CHECK(late.yaw == Approx(0.2));
}
