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
#include "dcmstress/control/whole_body_kind.hpp"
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

/// The QP whole-body controller's limits and task weights
/// (qp_whole_body_controller.hpp). Weights are dimensionless after each
/// task's residual is divided by its scale (docs/controller.md).
struct QpConfig {
  double torque_fraction = 0.8;         ///< 1, |tau_k| <= this fraction of the URDF effort of joint k
  double cop_margin = 0.02;             ///< m, each foot's CoP stays this far inside its sole polygon ...
  double saturated_cop_margin = 0.005;  ///< m, ... or this far, when the DCM law's force cannot be met
                                        ///< within cop_margin (the ankle strategy at its limit)
  double saturation_force = 0.02;       ///< 1, of the weight: the force error that counts as not met
  double min_normal_force = 10.0;       ///< N, least normal force of a foot in full contact
  double stance_damping = 20.0;         ///< 1/s, a stance sole's velocity decays at this rate
  double w_torso = 0.1;                 ///< torso orientation, per (rad/s^2 x 10 kg m^2 / (m g))^2
  double w_torque = 1e-3;               ///< torques, per (tau_k / effort_k)^2
  double w_cop = 1e-5;                  ///< each foot's moment about its sole centre, per (N m / (m g x 0.1 m))^2
  double w_leg_posture = 1e-4;          ///< leg joint accelerations toward the posture PD, per (rad/s^2 / 100)^2
  // Tracking that rejects model error (walking_controller.hpp; docs/equations.md).
  double k_i_xy = 1.0;              ///< 1/s^2, integral gain of the DCM law, x and y
  double k_i_z = 2.0;               ///< 1/s^2, integral gain of the DCM law's z: the CoM-height loop
  double integral_leak = 0.2;       ///< 1/s, bleed-off of the integral state
  double integral_limit = 0.05;     ///< m s, anti-windup bound of each axis of the integral state
  double weight_filter_time = 0.5;  ///< s, time constant of the weight estimate from the measured foot forces
};

struct ControllerConfig {
  WholeBodyKind kind = WholeBodyKind::InverseDynamics;
  double assumed_latency = 0.0;  ///< s, the sensing delay the controller predicts the measured state through
  QpConfig qp;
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
