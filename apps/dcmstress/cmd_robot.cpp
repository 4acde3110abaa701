/// @file
/// `dcmstress robot info DIR`: the summary of a robot folder's model.
/// `dcmstress robot check DIR`: validates a robot folder (URDF, robot.toml,
/// nominal stance); exit status 2 with a message naming the file and key or
/// element when something is wrong.

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "dcmstress/campaign/robot_config.hpp"
#include "dcmstress/campaign/robot_model.hpp"
#include "dcmstress/model/center_of_mass.hpp"
#include "dcmstress/model/data.hpp"
#include "dcmstress/model/kinematics.hpp"

namespace dcmstress::app {
namespace {

struct LoadedRobot {
  campaign::RobotConfig config;
  model::Model model;
  Eigen::VectorXd q_stance;
};

LoadedRobot load(const std::filesystem::path& folder) {
  campaign::RobotConfig config = campaign::load_robot_config(folder);
  model::Model model = campaign::build_robot_model(config);
  Eigen::VectorXd q_stance = campaign::robot_nominal_stance(model, config);
  return {std::move(config), std::move(model), std::move(q_stance)};
}

// x, or 0 when it would print as -0.000.
double printable(double x) { return std::abs(x) < 5e-4 ? 0.0 : x; }

// Length (x) and width (y) of the polygon's bounding box.
Eigen::Vector2d extent(const std::vector<Eigen::Vector2d>& polygon) {
  Eigen::Vector2d lo = polygon.front();
  Eigen::Vector2d hi = polygon.front();
  for (const auto& p : polygon) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return hi - lo;
}

std::string info_text(const LoadedRobot& robot) {
  const campaign::RobotConfig& config = robot.config;
  const model::Model& model = robot.model;
  model::Data data(model);
  model::forward_kinematics(model, data, robot.q_stance);
  model::center_of_mass(model, data);

  std::ostringstream out;
  out << std::fixed;
  out << config.name << " (" << config.folder.string() << ")\n";
  out << "  URDF          " << config.urdf.string() << "\n";
  out << "  total mass    " << std::setprecision(2) << model.total_mass() << " kg\n";
  out << "  joints        " << model.n_joints() << " (q: " << model.nq() << ", v: " << model.nv() << ")\n";
  out << "  nominal stance: knee bend " << std::setprecision(3) << config.stance.knee_bend << " rad, step width "
      << config.stance.step_width << " m, pelvis height " << robot.q_stance[2] << " m, CoM height "
      << data.p_W_com.z() << " m (DCM dz " << config.stance.com_height << " m)\n";
  const Eigen::Vector2d left = extent(config.feet.left.polygon);
  const Eigen::Vector2d right = extent(config.feet.right.polygon);
  out << "  feet          left " << config.feet.left.link << " " << left.x() << " m x " << left.y() << " m, right "
      << config.feet.right.link << " " << right.x() << " m x " << right.y() << " m; virtual foot "
      << config.feet.virtual_foot.x() << " m x " << config.feet.virtual_foot.y() << " m\n";
  out << "  step limits   +-" << config.step_limits.x << " m in x, +-" << config.step_limits.y
      << " m in y, at least " << config.step_limits.min_foot_distance << " m between the feet\n";

  out << "\n  links (" << model.bodies().size() << " bodies; frame: body, mass kg)\n";
  for (const model::Frame& frame : model.frames()) {
    const model::Body& body = model.bodies()[frame.body];
    out << "    " << std::left << std::setw(16) << frame.name << std::right << " " << std::setw(16) << body.name;
    if (body.name == frame.name) {
      out << std::setw(8) << std::setprecision(3) << body.inertia.mass;
    }
    out << "\n";
  }

  out << "\n  joints (in the order of q)       lower rad  upper rad  vel rad/s  effort Nm   stance rad\n";
  for (int k = 0; k < model.n_joints(); ++k) {
    const model::JointLimits& limits = model.joint_limits()[static_cast<std::size_t>(k)];
    out << "    " << std::setw(2) << k << "  " << std::left << std::setw(24)
        << model.joint_names()[static_cast<std::size_t>(k)] << std::right << std::setprecision(3) << std::setw(11)
        << limits.lower << std::setw(11) << limits.upper << std::setw(11) << limits.velocity << std::setw(11)
        << limits.effort << std::setw(13) << printable(robot.q_stance[7 + k]) << "\n";
  }
  return out.str();
}

}  // namespace

void add_robot_command(CLI::App& app) {
  CLI::App* robot_cmd = app.add_subcommand("robot", "Inspect and validate a robot folder (URDF + robot.toml)");
  robot_cmd->require_subcommand(1);
  auto folder = std::make_shared<std::string>();

  CLI::App* info = robot_cmd->add_subcommand("info", "Print the model summary: links, joints with limits, total mass, "
                                                 "CoM height in the nominal stance, foot sizes");
  info->add_option("DIR", *folder, "Robot folder, e.g. robots/toro")->required();
  info->callback([folder] { std::cout << info_text(load(*folder)); });

  CLI::App* check = robot_cmd->add_subcommand("check", "Validate a robot folder; exit status 2 with the reason if it is not valid");
  check->add_option("DIR", *folder, "Robot folder, e.g. robots/toro")->required();
  check->callback([folder] {
    const LoadedRobot robot = load(*folder);
    std::cout << *folder << ": OK (" << robot.config.name << ", " << robot.model.n_joints() << " joints, "
              << std::fixed << std::setprecision(2) << robot.model.total_mass() << " kg, nominal stance found)\n";
  });
}

}  // namespace dcmstress::app
