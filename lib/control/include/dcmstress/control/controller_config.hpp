#pragma once
/// @file
/// Everything the walking controller is configured with; plain data with
/// defaults and units. Loading it from robot.toml and campaign files lives in
/// lib/campaign.

#include <array>
#include <string>

#include <Eigen/Core>

#include "dcmstress/control/strategy.hpp"
#include "dcmstress/control/swing_trajectory.hpp"
#include "dcmstress/control/wrench_distribution.hpp"
#include "dcmstress/dcm/convex_polygon.hpp"
#include "dcmstress/dcm/step_limits.hpp"
#include "dcmstress/dcm/timing.hpp"

namespace dcmstress::control {

/// Gains of the whole-body controller.
struct Gains {
  Eigen::Vector3d k_xi{3.0, 3.0, 3.0};  ///< 1/s, DCM tracking gain K_xi (seed paper eq. (10))
  double swing_frequency = 20.0;        ///< rad/s, natural frequency of the swing-foot error
                                        ///< (position and orientation), critically damped
  double torso_frequency = 10.0;        ///< rad/s, natural frequency of the torso orientation
                                        ///< error (roll, pitch, yaw), critically damped
  double posture_frequency = 15.0;      ///< rad/s, natural frequency of the joint posture PD
                                        ///< (joints off the legs), critically damped, as
                                        ///< joint accelerations
};

/// Names of the model frames the controller works with.
struct ControllerFrames {
  std::string left_sole = "l_sole";  ///< sole frame: foot centre on the sole, foot axes
  std::string right_sole = "r_sole";
  std::string torso = "torso";  ///< frame whose orientation the torso task holds upright
};

/// Contact switching around lift-off and touchdown.
struct ContactConfig {
  double ramp_time = 0.03;        ///< s, a foot's load share ramps in/out over this time
  double touchdown_force = 30.0;  ///< N, normal force above which a foot counts as landed
};

struct ControllerConfig {
  dcm::Timing timing;  ///< T_SS, T_DS, dz
  Strategy strategy;
  Gains gains;
  /// m, the real soles (left, right), in their sole frames.
  std::array<dcm::ConvexPolygon, 2> foot_polygons{dcm::ConvexPolygon::rectangle(0.095, 0.0475),
                                                  dcm::ConvexPolygon::rectangle(0.095, 0.0475)};
  dcm::ConvexPolygon virtual_foot = dcm::ConvexPolygon::rectangle(0.05, 0.03);  ///< m, V~ (seed paper VI)
  dcm::StepLimits step_limits;
  SwingConfig swing;
  WrenchDistributionConfig wrench;
  ContactConfig contact;
  ControllerFrames frames;
};

}  // namespace dcmstress::control
