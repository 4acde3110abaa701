#include "dcmstress/robot/robot_config.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "dcmstress/dcm/convex_polygon.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/io/strict_toml_table.hpp"
#include "dcmstress/io/text_file.hpp"

namespace dcmstress::robot {

using io::parse_toml;
using io::StrictTomlTable;
namespace {

// z of the cross product of (b - a) and (c - b).
double turn(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = b - a;
  const Eigen::Vector2d w = c - b;
  return u.x() * w.y() - u.y() * w.x();
}

// Strictly convex, counter-clockwise, with the sole frame origin strictly inside.
bool convex_ccw_around_origin(const std::vector<Eigen::Vector2d>& polygon) {
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    if (!(turn(a, b, polygon[(i + 2) % n]) > 0.0) || !(turn(a, b, Eigen::Vector2d::Zero()) > 0.0)) {
      return false;
    }
  }
  return true;
}

FootConfig read_foot(StrictTomlTable table) {
  FootConfig foot;
  foot.link = table.string("link");
  foot.sole_offset = table.vector<3>("sole_offset", -1.0, 1.0, "m");
  foot.polygon = table.points("polygon", 3, -1.0, 1.0, "m");
  if (!convex_ccw_around_origin(foot.polygon)) {
    throw InputError(table.where("polygon") +
                     ": the foot polygon must be convex, its vertices counter-clockwise seen from above, "
                     "with the sole frame origin (the foot centre) strictly inside");
  }
  return foot;
}

/// The optional numerics of [sim]; absent keys keep SimConfig's defaults.
void read_sim_numerics(StrictTomlTable& table, sim::SimConfig& config) {
  if (table.has("dt")) config.dt = table.number("dt", 1e-4, 2e-3, "s");
  if (table.has("substeps")) config.substeps = static_cast<int>(table.whole_number("substeps", 1, 10, "(count)"));
  if (table.has("solver")) {
    const std::string name = table.string("solver");
    if (name == "mlcp") {
      config.solver = sim::ContactSolver::kMlcpDantzig;
    } else if (name == "sequential-impulse") {
      config.solver = sim::ContactSolver::kSequentialImpulse;
    } else {
      table.error("solver", "'" + name + "' is not a contact solver (allowed: mlcp, sequential-impulse)");
    }
  }
}

/// [paths]: free keys (package names), each a folder relative to the robot folder.
void read_paths(StrictTomlTable& root, const toml::table& document, const std::filesystem::path& folder,
                MeshConfig& meshes) {
  if (!root.has("paths")) return;
  std::vector<std::string> names;
  if (const toml::table* table = document.get_as<toml::table>("paths")) {
    for (const auto& [key, value] : *table) names.emplace_back(key.str());
  }
  const std::vector<std::string_view> keys(names.begin(), names.end());
  StrictTomlTable paths = root.table("paths", StrictTomlTable::Keys(keys));
  for (const std::string& name : names) {
    const std::filesystem::path package = folder / paths.string(name);
    std::error_code ec;
    if (!std::filesystem::is_directory(package, ec)) {
      paths.error(name, "no such folder " + package.string() + " (a package folder, relative to the robot folder)");
    }
    meshes.packages.emplace(name, package);
  }
}

/// [meshes] boxes: a list of links, or "non-feet".
void read_mesh_boxes(StrictTomlTable& root, MeshConfig& meshes) {
  if (!root.has("meshes")) return;
  StrictTomlTable table = root.table("meshes", {"boxes"});
  meshes.boxes_where = table.where("boxes");
  if (table.type("boxes") == toml::node_type::string) {
    const std::string value = table.string("boxes");
    if (value != "non-feet") {
      table.error("boxes", "'" + value + "' is not allowed (allowed: \"non-feet\", or a list of link names)");
    }
    meshes.box_non_feet = true;
  } else {
    meshes.box_links = table.strings("boxes", 1);
  }
}

/// m, the least distance of a sole polygon's origin to its edges (both feet).
double sole_inner_radius(const FeetConfig& feet) {
  double r = std::numeric_limits<double>::infinity();
  for (const auto* vertices : {&feet.left.polygon, &feet.right.polygon}) {
    const dcm::ConvexPolygon p = dcm::ConvexPolygon::from_vertices(std::span<const Eigen::Vector2d>(*vertices));
    for (std::size_t j = 0; j < p.size(); ++j) r = std::min(r, p.half_plane(j).offset);
  }
  return r;
}

/// [controller.qp]: every key optional, the defaults of control::QpConfig.
void read_qp_config(StrictTomlTable& controller, const FeetConfig& feet, control::QpConfig& qp) {
  StrictTomlTable t =
      controller.table("qp", {"torque_fraction", "cop_margin", "saturated_cop_margin", "saturation_force",
                              "min_normal_force", "stance_damping", "w_torso", "w_torque", "w_cop", "w_leg_posture",
                              "k_i_xy", "k_i_z", "integral_leak", "integral_limit", "weight_filter_time"});
  const auto read = [&](std::string_view key, double& value, double lower, double upper, std::string_view unit,
                        bool open_lower) {
    if (t.has(key)) value = t.number(key, lower, upper, unit, open_lower);
  };
  read("torque_fraction", qp.torque_fraction, 0.0, 1.0, "(fraction of the URDF effort)", true);
  read("cop_margin", qp.cop_margin, 0.0, 0.2, "m", false);
  read("saturated_cop_margin", qp.saturated_cop_margin, 0.0, 0.2, "m", false);
  read("saturation_force", qp.saturation_force, 0.0, 1.0, "(fraction of the weight)", false);
  read("min_normal_force", qp.min_normal_force, 0.0, 1e4, "N", false);
  read("stance_damping", qp.stance_damping, 0.0, 1e3, "1/s", false);
  read("w_torso", qp.w_torso, 0.0, 1e6, "(weight)", false);
  read("w_torque", qp.w_torque, 0.0, 1e6, "(weight)", false);
  read("w_cop", qp.w_cop, 0.0, 1e6, "(weight)", false);
  read("w_leg_posture", qp.w_leg_posture, 0.0, 1e6, "(weight)", false);
  read("k_i_xy", qp.k_i_xy, 0.0, 100.0, "1/s^2", false);
  read("k_i_z", qp.k_i_z, 0.0, 100.0, "1/s^2", false);
  read("integral_leak", qp.integral_leak, 0.0, 100.0, "1/s", false);
  read("integral_limit", qp.integral_limit, 0.0, 1.0, "m s", false);
  read("weight_filter_time", qp.weight_filter_time, 0.0, 100.0, "s", true);
  const double radius = sole_inner_radius(feet);
  if (qp.cop_margin >= radius)
    t.error("cop_margin", "must be less than the sole's " + std::to_string(radius) +
                              " m from its origin to its nearest edge (the CoP would have nowhere to go)");
  if (!t.has("saturated_cop_margin")) qp.saturated_cop_margin = std::min(qp.saturated_cop_margin, qp.cop_margin);
  if (qp.saturated_cop_margin > qp.cop_margin)
    t.error("saturated_cop_margin", "must not exceed cop_margin (" + std::to_string(qp.cop_margin) + " m)");
}

}  // namespace

RobotConfig parse_robot_config(const std::string& toml_text, const std::filesystem::path& file,
                               const std::filesystem::path& folder) {
  const toml::table document = parse_toml(toml_text, file);
  StrictTomlTable root(document, file, "",
                       {"name", "urdf", "feet", "stance", "step_limits", "controller", "sim", "paths", "meshes"});

  RobotConfig config;
  config.folder = folder;
  config.file = file;
  config.name = root.string("name");
  config.urdf = folder / root.string("urdf");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(config.urdf, ec)) {
    throw InputError(root.where("urdf") + ": no such file " + config.urdf.string() +
                     " (the URDF is named relative to the robot folder)");
  }

  read_paths(root, document, folder, config.meshes);
  read_mesh_boxes(root, config.meshes);

  StrictTomlTable feet = root.table("feet", {"virtual_foot", "left", "right"});
  config.feet.virtual_foot = feet.vector<2>("virtual_foot", 0.0, 1.0, "m", true);
  constexpr std::array<std::string_view, 3> foot_keys{"link", "sole_offset", "polygon"};
  config.feet.left = read_foot(feet.table("left", foot_keys));
  config.feet.right = read_foot(feet.table("right", foot_keys));

  StrictTomlTable stance =
      root.table("stance", {"knee_bend", "com_height", "step_width", "left_knee", "right_knee", "posture"});
  config.stance.knee_bend = stance.number("knee_bend", 0.0, std::numbers::pi, "rad");
  config.stance.com_height = stance.number("com_height", 0.0, 3.0, "m", true);
  config.stance.step_width = stance.number("step_width", 0.0, 2.0, "m", true);
  config.stance.left_knee = stance.string("left_knee");
  config.stance.right_knee = stance.string("right_knee");
  config.stance.posture = stance.named_numbers("posture", -2.0 * std::numbers::pi, 2.0 * std::numbers::pi, "rad");

  StrictTomlTable limits = root.table("step_limits", {"x", "y", "min_foot_distance"});
  config.step_limits.max_dx = limits.number("x", 0.0, 1.0, "m", true);
  config.step_limits.max_dy = limits.number("y", 0.0, 1.0, "m", true);
  config.step_limits.min_foot_distance = limits.number("min_foot_distance", 0.0, 2.0, "m");

  StrictTomlTable gains = root.table("controller", {"kind", "qp", "latency", "torso_link", "k_xi", "swing_frequency",
                                                    "torso_frequency", "posture_frequency"});
  if (gains.has("kind")) {
    const std::string kind = gains.string("kind");
    const auto parsed = control::whole_body_kind_from_name(kind);
    if (!parsed) gains.error("kind", "'" + kind + "' is not a whole-body controller (allowed: inverse-dynamics, qp)");
    config.controller_kind = *parsed;
  }
  if (gains.has("qp")) read_qp_config(gains, config.feet, config.qp);
  if (gains.has("latency")) config.controller_latency = gains.number("latency", 0.0, 0.1, "s");
  config.torso_link = gains.string("torso_link");
  control::Gains& c = config.controller;
  c.k_xi.setConstant(gains.number("k_xi", 0.0, 20.0, "1/s", true));
  c.swing_frequency = gains.number("swing_frequency", 0.0, 200.0, "rad/s", true);
  c.torso_frequency = gains.number("torso_frequency", 0.0, 200.0, "rad/s", true);
  c.posture_frequency = gains.number("posture_frequency", 0.0, 200.0, "rad/s", true);

  StrictTomlTable sim =
      root.table("sim", {"foot_friction", "ground_friction", "foot_foot_collision", "fall_pelvis_min_height",
                         "fall_com_support_distance", "dt", "substeps", "solver"});
  config.sim.foot_friction = sim.number("foot_friction", 0.0, 5.0, "(dimensionless)");
  config.sim.ground_friction = sim.number("ground_friction", 0.0, 5.0, "(dimensionless)");
  config.sim.foot_foot_collision = sim.boolean("foot_foot_collision");
  config.sim.fall.pelvis_min_height = sim.number("fall_pelvis_min_height", 0.0, 3.0, "m");
  config.sim.fall.com_max_distance_to_support = sim.number("fall_com_support_distance", 0.0, 5.0, "m", true);
  read_sim_numerics(sim, config.sim);
  config.sim.foot_links = {config.feet.left.link, config.feet.right.link};
  return config;
}

RobotConfig load_robot_config(const std::filesystem::path& robot_folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(robot_folder, ec)) {
    throw InputError(robot_folder.string() + ": no such robot folder (expected a folder with robot.toml and a URDF)");
  }
  const std::filesystem::path file = robot_folder / "robot.toml";
  std::error_code exists_error;
  if (!std::filesystem::is_regular_file(file, exists_error)) {
    throw InputError(file.string() + ": cannot read it (every robot folder needs a robot.toml)");
  }
  return parse_robot_config(io::read_text_file(file), file, robot_folder);
}

}  // namespace dcmstress::robot
