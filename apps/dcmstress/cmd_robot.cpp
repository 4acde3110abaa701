/// @file
/// `dcmstress robot info DIR`: the summary of a robot folder's model.
/// `dcmstress robot check DIR`: validates a robot folder (URDF, robot.toml,
/// nominal stance, collision meshes, the feet of both against each other,
/// what each whole-body engine builds from them, then a standing second on
/// each); exit status 2 with a message naming the file and key or element
/// when something is wrong.

#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "dcmstress/episode/standing_trial.hpp"
#include "dcmstress/robot/robot_assets.hpp"
#include "dcmstress/robot/robot_info.hpp"
#include "dcmstress/sim/simulation_check.hpp"

namespace dcmstress::app {

void add_robot_command(CLI::App& app) {
  CLI::App* robot_cmd =
      add_command(app, "robot", "Inspect (info) or validate (check) a robot folder: URDF + robot.toml", "");
  robot_cmd->require_subcommand(1);
  auto folder = std::make_shared<std::string>();

  CLI::App* info = robot_cmd->add_subcommand("info", "Print the model summary: links, joints with limits, total mass, "
                                                     "CoM height in the nominal stance, foot sizes");
  info->add_option("DIR", *folder, "Robot folder, e.g. robots/toro")->required();
  info->callback([folder] { std::cout << robot::robot_info_text(*folder); });

  CLI::App* check = robot_cmd->add_subcommand(
      "check",
      "Validate a robot folder (and stand it for 1 s in the simulator); exit status 2 with the reason if it is not valid");
  check->add_option("DIR", *folder, "Robot folder, e.g. robots/toro")->required();
  check->callback([folder] {
    const std::string ok = robot::robot_check_text(*folder);
    const robot::RobotAssets robot = robot::load_robot_assets(*folder);
    sim::check_simulation(*robot.urdf, robot.config.sim, robot.q_nominal,
                          robot.config.file.string() + " with the URDF " + robot.config.urdf.string());
    const std::string stood = episode::standing_trial(robot);
    std::cout << ok << stood;
  });
}

}  // namespace dcmstress::app
