#pragma once
/// @file
/// The robot of a RobotDescription as a MuJoCo model, generated in memory:
/// MJCF text (one body per segment, its principal inertia, a hinge per joint
/// with the URDF's limits, the collision primitives as geoms, a ground plane
/// and the rest of the static world), compiled by MuJoCo's XML reader from a
/// virtual file.

#include <memory>
#include <string>
#include <vector>

#include "dcmstress/sim/sim_config.hpp"
#include "dcmstress/sim/world.hpp"
#include "robot_description.hpp"

struct mjModel_;

namespace dcmstress::sim {

/// Contact and limit settings of the generated model (docs/mujoco.md, "Choices").
inline constexpr double kMujocoContactTimeConstant = 0.01;      ///< s, contact solref (MuJoCo's default: 0.02)
inline constexpr double kMujocoImpRatio = 10.0;                 ///< 1, friction to normal impedance, elliptic cones
inline constexpr double kMujocoLimitTimeConstant = 0.002;       ///< s, joint-limit solref (MuJoCo's default: 0.02)
inline constexpr int kMujocoMaxContacts = 100;                  ///< MJCF size nconmax
inline constexpr int kMujocoMaxConstraintRows = 500;            ///< MJCF size njmax
inline constexpr int kMujocoMaxContactsHeightField = 300;       ///< MJCF size nconmax with a height field
inline constexpr int kMujocoMaxRowsHeightField = 1500;          ///< MJCF size njmax with a height field
inline constexpr double kMujocoHeightFieldBase = 0.1;           ///< m, the height field's solid below its lowest vertex
inline constexpr double kMujocoHeightFieldElevationMin = 1e-6;  ///< m, the elevation range of a flat height field
/// m, margin and gap of mesh geoms: MuJoCo's plane-mesh collision adds the
/// hull vertices within the margin to the deepest one (up to 3), and the gap
/// keeps those not yet touching inactive (docs/mujoco.md, "Meshes").
inline constexpr double kMujocoMeshMargin = 0.001;

/// MuJoCo body `s + 1` is segment s (body 0 is the world); the geoms of body
/// 0 are the static world: geom 0 the ground plane (at world.base_height),
/// then world.boxes as geoms "world_box<k>", then the height field "terrain"
/// (its heights are written into the compiled model by
/// apply_mujoco_world, mujoco_world.hpp). Friction follows Bullet's rule: a
/// link's geom has the priority and the product of the link's and the
/// ground's coefficients; the feet meet each other (coefficient
/// foot_friction^2) only with foot_foot_collision. `foot_of_segment[s]`: the
/// foot segment s belongs to, -1 for none. A default world writes the text of
/// a robot on a plane at z = 0 alone.
std::string mujoco_mjcf(const RobotDescription& robot, const SimConfig& config, const World& world,
                        const std::vector<int>& foot_of_segment);

struct MujocoModelDeleter {
  void operator()(mjModel_* model) const noexcept;
};
using MujocoModelPtr = std::unique_ptr<mjModel_, MujocoModelDeleter>;

/// Compiles MJCF text. @throws std::runtime_error with MuJoCo's message.
MujocoModelPtr compile_mujoco_model(const std::string& mjcf);

}  // namespace dcmstress::sim
