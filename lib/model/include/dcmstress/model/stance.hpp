#pragma once
/// @file
/// The nominal stance: the configuration the simulator and the controller
/// start from.

#include <utility>
#include <vector>

#include <Eigen/Core>

#include "dcmstress/model/model.hpp"

namespace dcmstress::model {

/// What defines the nominal stance (robot.toml [stance] and [feet]).
struct StanceSpec {
  FrameId left_sole = 0;    ///< sole frame of the left foot (origin at the foot centre on the sole)
  FrameId right_sole = 0;   ///< sole frame of the right foot
  int left_knee = 0;        ///< joint index of the left knee
  int right_knee = 0;       ///< joint index of the right knee
  double knee_bend = 0.0;   ///< rad, both knee joints are held at this angle
  double step_width = 0.0;  ///< m, lateral distance of the two sole frame origins
  /// (joint index, rad): joints off the legs held at these positions; every
  /// other joint off the legs is at zero.
  std::vector<std::pair<int, double>> posture;
};

/// The configuration with: the base (root link) upright, both sole frames
/// flat on z = 0 with their axes aligned with W and their origins at
/// (0, +-step_width / 2, 0), both knees at knee_bend, the joints off the legs
/// at `posture` (else zero), and the CoM above x = 0 (the midpoint of the foot centres).
/// Solves for the base position and the other leg joints by Newton's method
/// on the sole poses and the CoM x, with the knees brought from 0 to
/// knee_bend in steps (a homotopy) so that it starts from the straight robot.
/// @throws dcmstress::InputError when a knee is not on its leg, a posture
///   joint is on a leg, or no such configuration is found (e.g. the step
///   width is out of reach).
Eigen::VectorXd nominal_stance(const Model& model, const StanceSpec& spec);

}  // namespace dcmstress::model
