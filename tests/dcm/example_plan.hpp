#pragma once
/// @file
/// Test helper: a turning walk of 8 footsteps with the paper's example timing.

#include <cstddef>

#include "dcmstress/dcm/footstep_plan.hpp"
#include "dcmstress/dcm/timing.hpp"

namespace dcmstress::dcm::test {

inline Timing example_timing() { return Timing{0.6, 0.2, 0.85}; }

/// Footstep 0 is the right foot (it swings first), footstep 1 the left one,
/// side by side; then 0.15 m steps along a centre line turning left by
/// 0.05 rad a step, the feet 0.2 m apart, the ground 0.02 m high.
inline FootstepPlan example_plan(std::size_t n = 8, std::size_t capacity = 16) {
  FootstepPlan plan(capacity);
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const bool left = k % 2 == 1;
    const double yaw = k < 2 ? 0.0 : 0.05 * static_cast<double>(k - 1);
    if (k >= 2) {
      centre += yaw_rotation(yaw) * Eigen::Vector2d(0.15, 0.0);
    }
    Footstep f;
    f.p_W << centre + yaw_rotation(yaw) * Eigen::Vector2d(0.0, left ? 0.1 : -0.1), 0.02;
    f.yaw = yaw;
    f.side = left ? Side::Left : Side::Right;
    plan.push_back(f);
  }
  return plan;
}

}  // namespace dcmstress::dcm::test
