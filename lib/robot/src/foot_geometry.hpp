#pragma once
/// @file
/// Internal to lib/robot: the feet of the URDF against robot.toml. The
/// simulator's feet are the one <collision> of each foot link, a box or a
/// mesh (its convex hull, or its bounding box where [meshes] boxes says so);
/// the controller's are the polygons of robot.toml on the sole frames. A foot
/// box of size 0 (which the simulator cannot use) or a polygon the foot does
/// not hold under the sole would let every episode end as `error` or be
/// judged on a foot the robot does not have.

#include <urdf_model/model.h>

#include "dcmstress/robot/robot_config.hpp"

namespace dcmstress::robot {

/// m, how far a polygon vertex may lie outside its foot box, and the sole plane off the box's bottom face.
inline constexpr double kFootTolerance = 0.005;

/// Checks both feet: each foot link has exactly one <collision>, a box of
/// positive size whose bottom face holds every vertex of the foot's polygon
/// (within kFootTolerance), or a mesh (config.sim.meshes filled) whose convex
/// hull holds them on its sole: the footprint of its vertices within
/// kFootTolerance of its lowest one (in the foot link frame), or, for a link
/// of the mesh box links, its bounding box as for a box.
/// @throws dcmstress::InputError naming robot.toml's key and the URDF link.
void check_foot_geometry(const urdf::ModelInterface& urdf, const RobotConfig& config);

}  // namespace dcmstress::robot
