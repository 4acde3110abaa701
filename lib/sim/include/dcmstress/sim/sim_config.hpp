#pragma once
/// @file
/// Plain configuration of the whole-body simulation (defaults in SI units).

#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dcmstress/sim/engine_kind.hpp"

namespace dcmstress::sim {

/// Contact and joint-limit solver of the Featherstone world.
enum class ContactSolver {
  kSequentialImpulse,  ///< btMultiBodyConstraintSolver (projected Gauss-Seidel)
  kMlcpDantzig,        ///< btMultiBodyMLCPConstraintSolver with btDantzigSolver
};

/// When an episode counts as fallen; checked after every step.
struct FallConfig {
  double pelvis_min_height = 0.6;            // m; the pelvis origin below this height is a fall (-inf disables)
  double com_max_distance_to_support = 0.3;  // m; horizontal CoM distance outside the support
                                             // polygon of the feet in contact (+inf disables)
};

/// The URDF's <mesh> collisions as data: lib/sim reads no files (lib/robot
/// reads them from the robot folder; docs/toro.md, "Meshes").
struct CollisionMeshes {
  /// By the <mesh filename> as the URDF writes it: m, the file's vertices in its
  /// own frame, before the URDF's scale.
  std::map<std::string, std::shared_ptr<const std::vector<Eigen::Vector3d>>, std::less<>> vertices;
  std::vector<std::string> box_links;  // links whose meshes collide as their bounding boxes, not their convex hulls
};

struct SimConfig {
  EngineKind engine = EngineKind::kBullet;  // a whole-body engine (simulates_whole_body)
  double dt = 1e-3;                         // s; one step(), torques held over it
  int substeps = 1;                         // Bullet steps of dt / substeps per step()
  ContactSolver solver = ContactSolver::kMlcpDantzig;
  int solver_iterations = 10;  // iterations of the sequential-impulse solver (also the MLCP fallback)
  double global_cfm = 1e-9;    // constraint force mixing; the MLCP needs >= 1e-9 (docs/bullet.md, pitfall 10)
  // Coulomb coefficients; Bullet's contact uses the product of the two bodies'
  // coefficients (foot_friction * ground_friction for a foot on the ground).
  double foot_friction = 0.9;                                  // the foot soles
  double ground_friction = 1.0;                                // the ground
  double link_friction = 0.5;                                  // every other link
  std::vector<std::string> foot_links = {"l_foot", "r_foot"};  // each with exactly one collision, a box or a mesh
  bool foot_foot_collision = false;  // let the feet collide with each other (no other self-collision)
  bool fixed_base = false;           // pin the base in place (cross-validation tests)
  Eigen::Vector3d gravity_W = Eigen::Vector3d(0.0, 0.0, -9.81);  // m/s^2
  FallConfig fall;
  CollisionMeshes meshes;
};

}  // namespace dcmstress::sim
