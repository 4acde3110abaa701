#pragma once
/// @file
/// Internal to lib/robot: the URDF's <mesh> collisions read from the robot
/// folder into the simulator's configuration, which reads no files.

#include <urdf_model/model.h>

#include "dcmstress/robot/robot_config.hpp"

namespace dcmstress::robot {

/// Reads the file of every <mesh> collision of the URDF (package:// names
/// through [paths], others relative to the URDF's folder) into
/// config.sim.meshes.vertices, and the links of [meshes] boxes into
/// config.sim.meshes.box_links ("non-feet": every link with a mesh but the feet).
/// @throws dcmstress::InputError naming the URDF, the link and the file for an
///         unknown package, a missing, unreadable or empty file, or a mesh
///         whose hull has no volume at its scale; naming robot.toml's
///         meshes.boxes for a link that is not in the URDF or has no mesh.
void load_collision_meshes(const urdf::ModelInterface& urdf, RobotConfig& config);

}  // namespace dcmstress::robot
