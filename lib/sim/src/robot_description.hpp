#pragma once
// The URDF as the simulator needs it, Eigen only: rigid segments (links joined
// by fixed joints, lumped), each with its principal-axes centre-of-mass frame,
// collision primitives and the revolute joint into it.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dcmstress/sim/sim_config.hpp"

namespace urdf {
class ModelInterface;
}

namespace dcmstress::sim {

struct CollisionPrimitive {
  enum class Kind { kBox, kCylinder, kSphere, kHull };
  Kind kind = Kind::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // m; box: edge lengths; cylinder: (radius, length, 0)
                                                   // along z; sphere: (radius, 0, 0); hull: unused
  std::vector<Eigen::Vector3d> vertices;           // m, hull: the vertices of a convex hull, in the shape frame
  Eigen::Isometry3d X_owner_shape = Eigen::Isometry3d::Identity();  // in the segment frame (Segment::shapes)
                                                                    // or the link frame (link_collisions)
};

/// Links rigidly attached to one another. The segment frame is the frame of
/// its first link (the child of the moving joint, or the root link).
struct Segment {
  std::string link;                                                  // URDF link whose frame is the segment frame
  int parent = -1;                                                   // parent segment; -1 for the base
  Eigen::Isometry3d X_parent_joint = Eigen::Isometry3d::Identity();  // joint frame at zero angle,
                                                                     // in the parent segment frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();                   // unit, in the segment (= joint) frame
  bool limited = false;                                              // false for continuous joints
  double lower = 0.0;                                                // rad
  double upper = 0.0;                                                // rad
  double effort = 0.0;                                               // Nm
  double mass = 0.0;                                                 // kg, > 0
  Eigen::Isometry3d X_segment_com = Eigen::Isometry3d::Identity();   // principal axes at the CoM
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();       // kg m^2, about X_segment_com
  std::vector<CollisionPrimitive> shapes;
};

struct LinkPlacement {
  int segment = 0;
  Eigen::Isometry3d X_segment_link = Eigen::Isometry3d::Identity();
};

struct RobotDescription {
  std::vector<Segment> segments;         // depth-first pre-order; segment i > 0 is Bullet link i - 1
  std::vector<std::string> joint_names;  // joint i moves segment i + 1
  std::map<std::string, LinkPlacement, std::less<>> links;
  std::map<std::string, std::vector<CollisionPrimitive>, std::less<>> link_collisions;  // per URDF link
  double total_mass = 0.0;

  /// @throws dcmstress::InputError for an unknown link name.
  const LinkPlacement& placement(std::string_view link) const;
};

/// `meshes` gives the vertices of the URDF's <mesh> collisions.
/// @throws dcmstress::InputError naming the robot, the element and what is
///         allowed when the URDF cannot be represented.
RobotDescription describe_robot(const urdf::ModelInterface& urdf, const CollisionMeshes& meshes = {});

}  // namespace dcmstress::sim
