#pragma once
/// @file
/// A robot folder (robots/<name>/): the URDF plus robot.toml, which says what
/// the URDF cannot (feet, stance, step limits, default gains, simulation
/// settings). Adding a robot is adding a folder. Schema and units:
/// robots/toro/robot.toml.

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "dcmstress/control/controller_config.hpp"
#include "dcmstress/dcm/step_limits.hpp"
#include "dcmstress/sim/sim_config.hpp"

namespace dcmstress::robot {

/// One foot: its URDF link and its sole frame (origin at the foot centre on
/// the sole, axes of the foot link).
struct FootConfig {
  std::string link;                                       ///< URDF link of the foot
  Eigen::Vector3d sole_offset = Eigen::Vector3d::Zero();  ///< m, sole frame origin in the foot link frame
  std::vector<Eigen::Vector2d> polygon;  ///< m, real foot polygon in the sole frame, convex, counter-clockwise
};

struct FeetConfig {
  FootConfig left;
  FootConfig right;
  /// m, length (x) and width (y) of the stepping strategy's virtual foot,
  /// a rectangle centred on the sole frame origin.
  Eigen::Vector2d virtual_foot = Eigen::Vector2d(0.10, 0.06);
};

struct StanceConfig {
  double knee_bend = 1.30;            ///< rad, knee angle of both legs in the nominal stance
  double com_height = 0.87;           ///< m, dz: the constant CoM height of the DCM, above the ground
  double step_width = 0.226;          ///< m, lateral distance of the foot centres
  std::string left_knee = "l_knee";   ///< URDF joint held at knee_bend
  std::string right_knee = "r_knee";  ///< URDF joint held at knee_bend
  /// rad, (URDF joint, position) of joints off the legs; the others off the legs are at zero
  std::vector<std::pair<std::string, double>> posture;
};

/// The URDF's <mesh> collisions: where their files are and which become boxes
/// (docs/toro.md, "Meshes").
struct MeshConfig {
  /// [paths]: package name -> folder (resolved against the robot folder), for package://NAME/...
  std::map<std::string, std::filesystem::path, std::less<>> packages;
  std::vector<std::string> box_links;  ///< [meshes] boxes: links whose meshes collide as their bounding boxes
  bool box_non_feet = false;           ///< [meshes] boxes = "non-feet": every link but the feet
  std::string boxes_where;             ///< "robot.toml:line: meshes.boxes", for later checks of the links
};

struct RobotConfig {
  std::filesystem::path folder;  ///< the robot folder
  std::filesystem::path file;    ///< its robot.toml
  std::string name;              ///< display name
  std::filesystem::path urdf;    ///< the URDF, resolved relative to the folder
  FeetConfig feet;
  StanceConfig stance;
  dcm::StepLimits step_limits;  ///< of the adjusted step, in the stance foot's sole frame
  control::Gains controller;    ///< default gains of the walking controller
  control::WholeBodyKind controller_kind = control::WholeBodyKind::InverseDynamics;  ///< [controller] kind
  control::QpConfig qp;
  double controller_latency = 0.0;   ///< s, [controller] latency: the delay the controller assumes ///< [controller.qp]
  std::string torso_link = "torso";  ///< URDF link whose orientation the torso task holds upright
  MeshConfig meshes;                 ///< [paths] and [meshes]
  sim::SimConfig sim;                ///< the simulator's settings: [sim] of robot.toml, foot_links from [feet];
                                     ///< its meshes filled by load_robot_assets
};

/// Reads `robot_folder`/robot.toml.
/// @throws dcmstress::InputError naming the file, the line and the key for a
///   missing folder or file, a TOML syntax error, an unknown key (with the
///   nearest valid one), a missing key, a wrong type, a value out of range, a
///   foot polygon that is not convex and counter-clockwise around the sole
///   origin, or a URDF file that does not exist.
RobotConfig load_robot_config(const std::filesystem::path& robot_folder);

/// The same from TOML text; `file` names it in messages, `folder` resolves the URDF.
RobotConfig parse_robot_config(const std::string& toml_text, const std::filesystem::path& file,
                               const std::filesystem::path& folder);

}  // namespace dcmstress::robot
