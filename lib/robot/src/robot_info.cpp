#include "dcmstress/robot/robot_info.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "dcmstress/model/center_of_mass.hpp"
#include "dcmstress/model/data.hpp"
#include "dcmstress/model/kinematics.hpp"
#include "dcmstress/robot/robot_config.hpp"
#include "dcmstress/robot/robot_model.hpp"

namespace dcmstress::robot {
namespace {

struct LoadedRobot {
  RobotConfig config;
  model::Model model;
  Eigen::VectorXd q_stance;
};

LoadedRobot load(const std::filesystem::path& folder) {
  RobotConfig config = load_robot_config(folder);
  model::Model model = build_robot_model(config);
  Eigen::VectorXd q_stance = robot_nominal_stance(model, config);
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

}  // namespace

std::string robot_info_text(const std::filesystem::path& folder) {
  const LoadedRobot robot = load(folder);
  const RobotConfig& config = robot.config;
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
      << config.stance.step_width << " m, pelvis height " << robot.q_stance[2] << " m, CoM height " << data.p_W_com.z()
      << " m (DCM dz " << config.stance.com_height << " m)\n";
  const Eigen::Vector2d left = extent(config.feet.left.polygon);
  const Eigen::Vector2d right = extent(config.feet.right.polygon);
  out << "  feet          left " << config.feet.left.link << " " << left.x() << " m x " << left.y() << " m, right "
      << config.feet.right.link << " " << right.x() << " m x " << right.y() << " m; virtual foot "
      << config.feet.virtual_foot.x() << " m x " << config.feet.virtual_foot.y() << " m\n";
  out << "  step limits   +-" << config.step_limits.max_dx << " m in x, +-" << config.step_limits.max_dy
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

std::string robot_check_text(const std::filesystem::path& folder) {
  const LoadedRobot robot = load(folder);
  std::ostringstream out;
  out << folder.string() << ": OK (" << robot.config.name << ", " << robot.model.n_joints() << " joints, " << std::fixed
      << std::setprecision(2) << robot.model.total_mass() << " kg, nominal stance found)\n";
  return out.str();
}

}  // namespace dcmstress::robot
