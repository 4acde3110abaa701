#pragma once
/// @file
/// Test support: TORO as robots/toro describes it (toro.urdf plus robot.toml),
/// for tests and benchmarks. Sole frames, knee bend, step width, posture and
/// every other robot.toml value are read from the file, never restated.
///
/// This header and src/toro.cpp are the only test code that uses the robot
/// folder reader (load_robot_config, build_robot_model, robot_nominal_stance,
/// load_robot_assets, controller_config of lib/robot): moving the reader
/// to another library changes these two files only. Target dcmstress::test_toro.
///
/// `source_root` is the project's source folder; the default "." is right for
/// the tests, which ctest runs in the source root.

#include <filesystem>

#include <Eigen/Core>

#include "dcmstress/control/controller_config.hpp"
#include "dcmstress/control/strategy.hpp"
#include "dcmstress/model/model.hpp"
#include "dcmstress/model/stance.hpp"
#include "dcmstress/robot/robot_assets.hpp"
#include "dcmstress/robot/robot_config.hpp"

namespace dcmstress::test {

/// A robot folder's robot.toml, parsed (folder, urdf, feet, stance, step_limits, controller, sim).
using RobotConfig = robot::RobotConfig;
/// What episodes share of a robot folder: config, URDF, model with sole frames, nominal stance.
using RobotAssets = robot::RobotAssets;

/// robots/toro under source_root.
std::filesystem::path toro_folder(const std::filesystem::path& source_root = ".");

/// robots/toro/robot.toml, parsed and checked once per source root.
const RobotConfig& toro_config(const std::filesystem::path& source_root = ".");

/// The URDF that robot.toml names (robots/toro/toro.urdf).
std::filesystem::path toro_urdf(const std::filesystem::path& source_root = ".");

/// TORO's lib/model model with the sole frames "l_sole" and "r_sole" at
/// robot.toml's feet.left/right.sole_offset (axes of the foot links).
model::Model load_toro_model(const std::filesystem::path& source_root = ".");

/// robot.toml's [stance] on a model from load_toro_model: sole frames, knee
/// joints, knee_bend, step_width and posture.
model::StanceSpec toro_stance_spec(const model::Model& model, const std::filesystem::path& source_root = ".");

/// The nominal stance of robot.toml (model::nominal_stance of toro_stance_spec),
/// checked as `dcmstress` checks it: joints within limits, CoM height at
/// [stance] com_height.
Eigen::VectorXd toro_nominal_stance(const model::Model& model, const std::filesystem::path& source_root = ".");

/// The whole robot folder as episodes load it, once per source root.
const RobotAssets& toro_assets(const std::filesystem::path& source_root = ".");

/// The walking controller's configuration for TORO at a gait timing (s) and
/// strategy, as episodes build it from robot.toml.
control::ControllerConfig toro_controller_config(double t_ss, double t_ds, const control::Strategy& strategy = {},
                                                 const std::filesystem::path& source_root = ".");

}  // namespace dcmstress::test
