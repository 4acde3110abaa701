#include <catch2/catch.hpp>

#include <random>

#include "dcmstress/dcm/step_limits.hpp"

using namespace dcmstress::dcm;

namespace {

Footstep foot(double x, double y, double yaw, Side side) {
  Footstep f;
  f.p_W << x, y, 0.0;
  f.yaw = yaw;
  f.side = side;
  return f;
}

Eigen::Vector2d in_frame(const Footstep& stance, const Eigen::Vector2d& p_W) {
  return yaw_rotation(stance.yaw).transpose() * (p_W - stance.p_W.head<2>());
}

}  // namespace

TEST_CASE("a step inside the limits is unchanged") {
  const Footstep stance = foot(0.3, 0.1, 0.4, Side::Right);
  const Footstep nominal = foot(0.3 + 0.15 * std::cos(0.4) - 0.2 * std::sin(0.4),
                                0.1 + 0.15 * std::sin(0.4) + 0.2 * std::cos(0.4), 0.4, Side::Left);
  const Eigen::Vector2d p = nominal.p_W.head<2>() + yaw_rotation(stance.yaw) * Eigen::Vector2d(0.05, 0.03);
  const ClampedStep c = clamp_to_step_limits(stance, nominal, p, StepLimits{});
  CHECK_FALSE(c.clamped);
  CHECK(c.p_W == p);
}

TEST_CASE("clamping keeps the box around the nominal step and the minimum foot distance") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const StepLimits limits;
  for (const Side swing : {Side::Left, Side::Right}) {
    const double s = swing == Side::Left ? 1.0 : -1.0;
    const Footstep stance = foot(1.0, -0.5, -0.7, swing == Side::Left ? Side::Right : Side::Left);
    const Eigen::Vector2d d_nominal(0.15, s * 0.2);
    const Eigen::Vector2d p_nominal = stance.p_W.head<2>() + yaw_rotation(stance.yaw) * d_nominal;
    const Footstep nominal = foot(p_nominal.x(), p_nominal.y(), stance.yaw, swing);
    for (int trial = 0; trial < 2000; ++trial) {
      const Eigen::Vector2d p(1.0 + u(rng), -0.5 + u(rng));
      const ClampedStep c = clamp_to_step_limits(stance, nominal, p, limits);
      const Eigen::Vector2d d = in_frame(stance, c.p_W);
      CHECK(s * d.y() >= limits.min_foot_distance - 1e-12);
      CHECK(std::abs(d.x() - d_nominal.x()) <= limits.max_dx + 1e-12);
      CHECK(std::abs(d.y() - d_nominal.y()) <= limits.max_dy + 1e-12);
      // Clamping a clamped step changes nothing.
      CHECK((clamp_to_step_limits(stance, nominal, c.p_W, limits).p_W - c.p_W).norm() < 1e-12);
    }
  }
}

TEST_CASE("the minimum foot distance wins over the box") {
  const Footstep stance = foot(0.0, 0.0, 0.0, Side::Right);
  const Footstep nominal = foot(0.1, 0.0, 0.0, Side::Left);  // planned in line with the stance foot
  const StepLimits limits{0.2, 0.15, 0.18};
  const ClampedStep c = clamp_to_step_limits(stance, nominal, Eigen::Vector2d(0.1, -0.3), limits);
  CHECK(c.clamped);
  CHECK(c.p_W.isApprox(Eigen::Vector2d(0.1, 0.18)));
}

TEST_CASE("invalid limits are rejected") {
  CHECK_THROWS_WITH(validate(StepLimits{-0.1, 0.15, 0.18}), Catch::Contains("max_dx"));
  CHECK_THROWS_WITH(validate(StepLimits{0.2, 0.15, std::nan("")}), Catch::Contains("min_foot_distance"));
}
