#pragma once
/// @file
/// Footstep plans from a gait spec: forward, backward, sideways, turning and
/// stepping in place.
///
/// The walk is laid out along a path of "mid-feet" poses m_0, m_1, ...: m_0 is
/// the midpoint of the two feet at the start, with their mean heading. Each
/// step advances the pose in its own frame by (step_length, lateral, turn) and
/// puts the swinging foot at half the step width to its side. The lateral
/// advance is taken only by steps of the leading foot (the foot on the side of
/// the sideways motion); the trailing foot closes to the step width again, so
/// the feet never cross. After `steps` steps one closing step puts the last
/// foot beside the other, and the walk ends standing with both feet parallel.
///
/// The plan follows the index convention of dcm/footstep_plan.hpp: footstep 0
/// is the initial position of the foot that swings first, footstep 1 the other
/// foot, then `steps + 1` landings.

#include <Eigen/Core>

#include "dcmstress/dcm/footstep_plan.hpp"

namespace dcmstress::control {

struct GaitSpec {
  int steps = 10;             ///< advancing steps, before the closing step (>= 1)
  double step_length = 0.15;  ///< m along the heading per step (< 0: backward)
  double step_lateral = 0.0;  ///< m sideways per leading-foot step (> 0: to the left)
  double step_width = 0.2;    ///< m between the foot centres, across the heading
  double turn = 0.0;          ///< rad of heading change per step (> 0: to the left)
  bool operator==(const GaitSpec&) const = default;
};

/// Which foot swings first: the foot on the side of the sideways motion, else
/// the foot on the side of the turn, else the left foot.
dcm::Side first_swing_side(const GaitSpec& spec) noexcept;

/// The footstep plan of the spec starting from the two feet on the ground
/// (sole centres and yaws). The plan's capacity is its size plus
/// `spare_capacity`, for footsteps a controller may add later.
/// @throws std::invalid_argument if steps < 1 or step_width <= 0.
dcm::FootstepPlan plan_gait(const GaitSpec& spec, const dcm::Footstep& left_foot, const dcm::Footstep& right_foot,
                            std::size_t spare_capacity = 0);

}  // namespace dcmstress::control
