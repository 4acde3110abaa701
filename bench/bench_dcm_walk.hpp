#pragma once
/// @file
/// Benchmark helper: a straight walk of n footsteps (0.15 m steps, feet 0.2 m apart).

#include <cstddef>

#include "dcmstress/dcm/footstep_plan.hpp"

namespace dcmstress::bench {

inline dcm::FootstepPlan straight_walk(std::size_t n) {
  dcm::FootstepPlan plan(n);
  for (std::size_t k = 0; k < n; ++k) {
    dcm::Footstep f;
    const bool left = k % 2 == 1;
    f.p_W << 0.15 * static_cast<double>(k < 2 ? 0 : k - 1), left ? 0.1 : -0.1, 0.0;
    f.side = left ? dcm::Side::Left : dcm::Side::Right;
    plan.push_back(f);
  }
  return plan;
}

}  // namespace dcmstress::bench
