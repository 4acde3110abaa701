#pragma once
/// @file
/// One episode: a robot walks a gait under a strategy, optionally pushed on a
/// link and disturbed on the swing foot. Plain data with defaults and units;
/// episode_toml.hpp reads it from a file, the campaign engine samples it.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "dcmstress/control/gait.hpp"
#include "dcmstress/control/strategy.hpp"
#include "dcmstress/control/whole_body_kind.hpp"
#include "dcmstress/dcm/phase.hpp"
#include "dcmstress/sim/engine_kind.hpp"

namespace dcmstress::episode {

/// An instant of the walk: `offset` seconds into a phase of a step
/// (step i: single support on footstep i, then its double support; the
/// index convention of dcm/phase.hpp).
struct PhaseTime {
  std::size_t step = 3;
  dcm::Support support = dcm::Support::Single;
  double offset = 0.05;  ///< s into the phase, within [0, phase duration)
  bool operator==(const PhaseTime&) const = default;
};

/// A force on a link over a time window, as the impulse it delivers.
struct Perturbation {
  PhaseTime at;                                     ///< when it starts
  double direction_deg = 180.0;                     ///< deg, in the robot's heading frame: 0 forward, 90 left,
                                                    ///< 180 backward, 270 right
  double impulse = 0.0;                             ///< N s, > 0; the force is impulse / duration
  double duration = 0.1;                            ///< s, > 0
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< m, point of application, link frame
  bool operator==(const Perturbation&) const = default;
};

/// A push on the upper body (seed paper section VI).
struct Push {
  std::string link = "torso";
  Perturbation force;
  bool operator==(const Push&) const = default;
};

/// A force on the swing foot during a single support (stumble).
struct SwingDisturbance {
  Perturbation force;  ///< `at` must be a single support; applied at the sole centre unless
                       ///< `point` (foot link frame) is given
  bool at_sole = true;
  bool operator==(const SwingDisturbance&) const = default;
};

/// How an episode ends and how its outcome is judged.
struct Termination {
  double settle_time = 1.0;       ///< s after the walk (or after the last perturbation, when
                                  ///< walk_to_end is false) the robot must stand without falling
  bool walk_to_end = true;        ///< judge only after the whole walk; false: judge settle_time
                                  ///< after the last perturbation (faster, but a robot that
                                  ///< stumbles on later can be judged recovered)
  double dcm_error_bound = 0.05;  ///< m, recovered only if |xi - xi_plan| (the plan as updated at
                                  ///< touchdowns) stayed below this for hold_time before the end
  double hold_time = 0.5;         ///< s
  double max_time = 120.0;        ///< s of simulated time at most
  bool operator==(const Termination&) const = default;
};

/// The ground the robot walks on, unseen by the controller (its plan stays flat, rigid, z = 0).
struct Ground {
  std::optional<double> friction;   ///< 1, the soles' coefficient on the ground; default: the robot's
                                    ///< foot x ground coefficients
  double step_height = 0.0;         ///< m, a step up (> 0) or down (< 0) under footstep step_footstep; 0: none
  std::size_t step_footstep = 4;    ///< the first footstep on the new level (0, 1: the initial feet)
  double roughness = 0.0;           ///< m, standard deviation of the ground's heights; 0: flat
  double roughness_cell = 0.05;     ///< m, vertex spacing of the rough ground
  std::optional<double> stiffness;  ///< N/m per sole; default: rigid
  std::optional<double> damping;    ///< N s/m per sole; default: 0.01 s x stiffness
  bool is_default() const { return *this == Ground{}; }
  bool operator==(const Ground&) const = default;
};

/// A box across the swing path of the foot landing on `footstep`, unseen by the controller.
struct Obstacle {
  double height = 0.0;       ///< m above the ground; 0: none
  std::size_t footstep = 4;  ///< the footstep whose swing it lies across
  double position = 0.5;     ///< its centre along the swing path, 0 at lift-off, 1 at the footstep
  double depth = 0.02;       ///< m, along the path
  double width = 0.15;       ///< m, across the path
  bool is_default() const { return *this == Obstacle{}; }
  bool operator==(const Obstacle&) const = default;
};

/// How the simulated robot differs from the controller's model.
struct ModelError {
  double mass_scale = 1.0;                                  ///< 1, every link's mass and inertia times this
  double payload_mass = 0.0;                                ///< kg, a point mass fixed to the torso link
  Eigen::Vector3d payload_point = Eigen::Vector3d::Zero();  ///< m, the payload in the torso link frame
  bool is_default() const { return *this == ModelError{}; }
  bool operator==(const ModelError&) const = default;
};

/// What the controller measures: the true state `latency` old plus white noise (standard deviations).
struct Sensing {
  double joint_position_noise = 0.0;  ///< rad
  double joint_velocity_noise = 0.0;  ///< rad/s
  double base_noise = 0.0;            ///< rad, of the base orientation
  double base_rate_noise = 0.0;       ///< rad/s, of the base angular velocity
  double base_velocity_noise = 0.0;   ///< m/s, of the base linear velocity
  double latency = 0.0;               ///< s, a whole number of control ticks
  bool is_default() const { return *this == Sensing{}; }
  bool operator==(const Sensing&) const = default;
};

struct EpisodeSpec {
  std::filesystem::path robot = "robots/toro";
  sim::EngineKind engine = sim::EngineKind::kBullet;  ///< what simulates the episode
  control::GaitSpec gait;                             ///< its step_width is replaced by `step_width` below
  std::optional<double> step_width;                   ///< m between the foot centres; default: the robot's stance
  double t_ss = 0.5;                                  ///< s, single support
  double t_ds = 0.1;                                  ///< s, double support
  double swing_apex = 0.06;                           ///< m, swing-foot lift
  double stand_time = 1.5;                            ///< s standing before the walk starts (the DCM reference
                                                      ///< leaves its rest point e^(-t/b) before the walk: 1.5 s
                                                      ///< start it within 0.1 mm of rest)
  control::Strategy strategy;
  std::optional<control::WholeBodyKind> controller;  ///< the whole-body controller; default: robot.toml's
                                                     ///< [controller] kind
  std::optional<Push> push;
  std::optional<SwingDisturbance> swing_disturbance;
  Termination termination;
  Ground ground;
  Obstacle obstacle;
  ModelError model;
  Sensing sensing;
  std::uint64_t seed = 1;  ///< of the rough ground's heights and the sensing noise
  /// Which stream of `seed` they draw from (a campaign: the case index; an episode file: 0).
  std::uint64_t stream = 0;
  /// Whether ground, obstacle, model and sensing are all at their defaults (today's world).
  bool world_is_default() const {
    return ground.is_default() && obstacle.is_default() && model.is_default() && sensing.is_default();
  }
  bool operator==(const EpisodeSpec&) const = default;
};

}  // namespace dcmstress::episode
