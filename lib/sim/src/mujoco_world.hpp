#pragma once
/// @file
/// The parts of the static world (dcmstress/sim/world.hpp) that MJCF text
/// cannot say, written into a compiled MuJoCo model: the height field's
/// heights and the compliant ground's contact parameters (docs/mujoco.md,
/// "The world").

#include <vector>

#include "dcmstress/sim/world.hpp"

struct mjModel_;

namespace dcmstress::sim {

/// Constant impedance of a compliant ground's contacts (solimp d): 1.
inline constexpr double kMujocoCompliantImpedance = 0.9;

/// Writes world.height_field's heights into `m` (normalised to its elevation range) and, for a
/// compliant world, every robot geom's solref and solimp, so that a sole's four corner contacts
/// at rest give world.compliance's stiffness and, in the soft limit, its damping. Call once after
/// compiling the MJCF of mujoco_mjcf(..., world, ...), before the first mj_resetData.
void apply_mujoco_world(mjModel_& m, const World& world);

/// Per geom of `m`: whether it is an obstacle box of `world` (a link touching it is no fall).
std::vector<bool> mujoco_obstacle_geoms(const mjModel_& m, const World& world);

}  // namespace dcmstress::sim
