#pragma once
/// @file
/// What the simulated world holds besides the robot, and how the simulated robot differs from
/// its URDF: plain data, engine-neutral, built alike by every whole-body engine
/// (docs/bullet.md, docs/mujoco.md, "The world"). The defaults are a flat rigid ground at
/// z = 0 and the URDF's own robot. The controller never sees any of it.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dcmstress::sim {

/// A ground that yields: under one flat sole resting on it (its four corners together) the
/// normal force is f_z = stiffness * sink + damping * sink rate.
struct Compliance {
  double stiffness = 2e5;  ///< N/m, per sole
  double damping = 2e3;    ///< N s/m, per sole
};

/// A static box on the ground or in the air: a step, a platform, an obstacle.
struct WorldBox {
  Eigen::Isometry3d X_W_box = Eigen::Isometry3d::Identity();  ///< m, its centre and axes
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero();        ///< m, along its axes
  bool obstacle = false;  ///< a non-foot link touching it is no fall (a shin tripping on it)
};

/// A grid of ground heights. Vertex (i, j) is at p_W_center + cell (i - (nx - 1)/2, j - (ny - 1)/2)
/// with height heights[j nx + i]; each grid cell is two triangles split along its diagonal from
/// vertex (i, j) to (i + 1, j + 1), the same triangles on every engine. Outside the grid the flat
/// ground (World::base_height) remains.
struct HeightField {
  Eigen::Vector2d p_W_center = Eigen::Vector2d::Zero();  ///< m
  double cell = 0.05;                                    ///< m, vertex spacing along x and y
  int nx = 0;                                            ///< vertices along x, >= 2
  int ny = 0;                                            ///< vertices along y, >= 2
  std::vector<double> heights;                           ///< m, nx * ny, row j after row j - 1
};

/// The static world. A default World is today's flat rigid ground at z = 0 and builds exactly
/// the engine objects (Bullet) and model text (MuJoCo) of a Simulator without a World.
struct World {
  double base_height = 0.0;                 ///< m, the top of the flat ground
  std::vector<WorldBox> boxes;              ///< static boxes, each with the ground's friction
  std::optional<HeightField> height_field;  ///< an uneven patch
  std::optional<Compliance> compliance;     ///< every ground part yields; rigid when absent

  /// Whether this is the flat rigid ground at z = 0 with nothing on it.
  bool is_default() const;
};

/// How the simulated robot differs from its URDF (the controller's model stays the URDF's).
struct BodyError {
  double mass_scale = 1.0;                                   ///< 1, every segment's mass and inertia times this
  double payload_mass = 0.0;                                 ///< kg, a point mass rigidly fixed to payload_link
  std::string payload_link;                                  ///< a URDF link; only read when payload_mass > 0
  Eigen::Vector3d p_link_payload = Eigen::Vector3d::Zero();  ///< m, the payload in the payload link's frame

  /// Whether the robot is the URDF's.
  bool is_default() const;
};

/// Checks the ranges of every field: base height in [-10, 10] m, boxes with half sizes in
/// (0, 100] m and centres within 1000 m, a height field with nx, ny >= 2 and nx ny <= 10^6,
/// cell in (0, 10] m, one finite height per vertex, stiffness in (0, 1e9] N/m, damping in
/// [kMinCompliantDamping, 1e7] N s/m.
/// @throws dcmstress::InputError naming the field, its value and what is allowed.
void validate(const World& world);

/// Checks mass_scale in (0, 10], payload_mass in [0, 1000] kg and, with a payload, that the
/// payload point is within 2 m of the link origin (the link itself is checked by the Simulator).
/// @throws dcmstress::InputError naming the field, its value and what is allowed.
void validate(const BodyError& error);

/// N s/m per sole: Bullet adds the robot colliders' own contact damping of 0.1 N s/m per corner
/// in parallel (docs/bullet.md, pitfall 17), so a sole's ground damping must leave room for it.
inline constexpr double kMinCompliantDamping = 0.4;

}  // namespace dcmstress::sim
