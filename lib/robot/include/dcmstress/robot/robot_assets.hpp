#pragma once
/// @file
/// Everything of a robot folder that episodes share read-only: the parsed
/// config, the URDF for the simulator, the controller's model and the
/// nominal stance. Built once per run; every episode builds its own Bullet
/// world, model workspace and controller from it.

#include <filesystem>
#include <memory>

#include <Eigen/Core>

#include "dcmstress/control/controller_config.hpp"
#include "dcmstress/model/model.hpp"
#include "dcmstress/robot/robot_config.hpp"

namespace urdf {
class ModelInterface;
}

namespace dcmstress::robot {

struct RobotAssets {
  RobotConfig config;
  std::shared_ptr<const urdf::ModelInterface> urdf;  ///< for the simulator
  model::Model model;                                ///< with the sole frames
  Eigen::VectorXd q_nominal;                         ///< nominal stance (7 + n)
};

/// Loads and checks a robot folder (robot.toml, URDF, model, nominal stance).
/// @throws dcmstress::InputError naming the file and key or element at fault.
RobotAssets load_robot_assets(const std::filesystem::path& robot_folder);

/// The controller settings of the robot for a gait timing and strategy. Its
/// friction cone uses 70 % of the foot-ground friction (foot x ground
/// coefficient, as Bullet combines them), as a margin.
control::ControllerConfig controller_config(const RobotConfig& config, double t_ss, double t_ds,
                                            const control::Strategy& strategy);

}  // namespace dcmstress::robot
