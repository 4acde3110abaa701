#pragma once
/// @file
/// Kinematic step limits of the stepping strategy (seed paper section VI),
/// applied in the frame of the foot that stands while the adjusted foot lands.

#include <Eigen/Core>

#include "dcmstress/dcm/footstep_plan.hpp"

namespace dcmstress::dcm {

struct StepLimits {
  double max_dx = 0.20;             ///< m, |x - x_nominal| of the step in the stance frame
  double max_dy = 0.15;             ///< m, |y - y_nominal| of the step in the stance frame
  double min_foot_distance = 0.18;  ///< m, lateral distance from the stance foot, toward the swing foot's side
};

/// Throws std::invalid_argument naming the field unless every limit is finite and >= 0.
void validate(const StepLimits& limits);

struct ClampedStep {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< m, landing position after clamping, world xy
  bool clamped = false;                           ///< true if a limit was active
};

/// Clamps a candidate landing position p_W_step (world xy) of the foot
/// `nominal` (its planned footstep) to the limits, in the frame of `stance`:
/// d = R_stance^T (p - p_stance) must lie in the box of half sizes
/// (max_dx, max_dy) around the nominal d, and s d_y >= min_foot_distance,
/// with s = +1 for a left swing foot, -1 for a right one. Where the box and
/// the minimum distance disagree, the minimum distance wins (no foot collision).
ClampedStep clamp_to_step_limits(const Footstep& stance, const Footstep& nominal, const Eigen::Vector2d& p_W_step,
                                 const StepLimits& limits) noexcept;

}  // namespace dcmstress::dcm
