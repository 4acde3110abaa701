#include "robot_description.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <urdf_model/model.h>

#include "dcmstress/input_error.hpp"
#include "mesh_collider.hpp"
#include "principal_axes.hpp"

namespace dcmstress::sim {
namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  double qx = 0.0, qy = 0.0, qz = 0.0, qw = 1.0;
  pose.rotation.getQuaternion(qx, qy, qz, qw);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

/// Mass, first moment and inertia about the segment origin, in the segment
/// frame, summed over the segment's links.
struct MassSums {
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_origin = Eigen::Matrix3d::Zero();

  void add(double m, const Eigen::Vector3d& p_S_c, const Eigen::Matrix3d& I_S_c) {
    mass += m;
    first_moment += m * p_S_c;
    inertia_origin += I_S_c + m * (p_S_c.squaredNorm() * Eigen::Matrix3d::Identity() - p_S_c * p_S_c.transpose());
  }
};

class Builder {
 public:
  Builder(const urdf::ModelInterface& urdf, const CollisionMeshes& meshes) : urdf_(urdf), meshes_(meshes) {}

  RobotDescription build() {
    const urdf::LinkConstSharedPtr root = urdf_.getRoot();
    if (!root) fail("<robot>", "has no root link");
    Segment base;
    base.link = root->name;
    open_segment(std::move(base));
    visit(*root, 0, Eigen::Isometry3d::Identity());
    close_segments();
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& element, const std::string& what) const {
    throw InputError("URDF robot '" + urdf_.getName() + "', " + element + ": " + what);
  }

  void open_segment(Segment segment) {
    out_.segments.push_back(std::move(segment));
    sums_.emplace_back();
  }

  void visit(const urdf::Link& link, int segment, const Eigen::Isometry3d& X_S_L) {
    out_.links[link.name] = LinkPlacement{segment, X_S_L};
    add_inertial(link, segment, X_S_L);
    add_collisions(link, segment, X_S_L);

    std::vector<urdf::JointSharedPtr> children = link.child_joints;
    std::sort(children.begin(), children.end(), [](const auto& a, const auto& b) { return a->name < b->name; });
    for (const auto& joint : children) {
      const urdf::LinkConstSharedPtr child = urdf_.getLink(joint->child_link_name);
      if (!child) fail("joint '" + joint->name + "'", "its child link '" + joint->child_link_name + "' does not exist");
      const Eigen::Isometry3d X_L_J = to_isometry(joint->parent_to_joint_origin_transform);
      switch (joint->type) {
        case urdf::Joint::FIXED: visit(*child, segment, X_S_L * X_L_J); break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
          visit(*child, open_moving_segment(*joint, segment, X_S_L * X_L_J), Eigen::Isometry3d::Identity());
          break;
        default:
          fail("joint '" + joint->name + "'", "this joint type is not supported; allowed: revolute, continuous, fixed");
      }
    }
  }

  int open_moving_segment(const urdf::Joint& joint, int parent, const Eigen::Isometry3d& X_P_J) {
    Segment s;
    s.link = joint.child_link_name;
    s.parent = parent;
    s.X_parent_joint = X_P_J;
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!(axis.norm() > 1e-12)) fail("joint '" + joint.name + "'", "the axis must be a non-zero vector");
    s.axis = axis.normalized();
    const std::string element = "joint '" + joint.name + "'";
    if (!joint.limits || !(joint.limits->effort > 0.0)) {
      fail(element, "needs <limit effort=\"...\"> with an effort > 0 Nm (torques are clamped to it)");
    }
    s.effort = joint.limits->effort;
    if (joint.type == urdf::Joint::REVOLUTE) {
      if (!(joint.limits->lower < joint.limits->upper)) {
        fail(element, "a revolute joint needs lower < upper in <limit> (use type continuous for no limits)");
      }
      s.limited = true;
      s.lower = joint.limits->lower;
      s.upper = joint.limits->upper;
    }
    out_.joint_names.push_back(joint.name);
    open_segment(std::move(s));
    return static_cast<int>(out_.segments.size()) - 1;
  }

  void add_inertial(const urdf::Link& link, int segment, const Eigen::Isometry3d& X_S_L) {
    if (!link.inertial) return;
    const urdf::Inertial& in = *link.inertial;
    if (!(in.mass >= 0.0)) fail("link '" + link.name + "'", "the mass must be >= 0 kg");
    Eigen::Matrix3d I_c;
    I_c << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Isometry3d X_S_c = X_S_L * to_isometry(in.origin);
    const Eigen::Matrix3d R = X_S_c.linear();
    sums_[segment].add(in.mass, X_S_c.translation(), R * I_c * R.transpose());
  }

  void add_collisions(const urdf::Link& link, int segment, const Eigen::Isometry3d& X_S_L) {
    std::vector<CollisionPrimitive>& in_link = out_.link_collisions[link.name];
    for (const auto& collision : link.collision_array) {
      if (!collision || !collision->geometry) continue;
      CollisionPrimitive c;
      c.X_owner_shape = to_isometry(collision->origin);
      const urdf::Geometry& g = *collision->geometry;
      switch (g.type) {
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(g);
          c.kind = CollisionPrimitive::Kind::kBox;
          c.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cyl = static_cast<const urdf::Cylinder&>(g);
          c.kind = CollisionPrimitive::Kind::kCylinder;
          c.size = Eigen::Vector3d(cyl.radius, cyl.length, 0.0);
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& sphere = static_cast<const urdf::Sphere&>(g);
          c.kind = CollisionPrimitive::Kind::kSphere;
          c.size = Eigen::Vector3d(sphere.radius, 0.0, 0.0);
          break;
        }
        case urdf::Geometry::MESH: {
          const Eigen::Isometry3d X_link_collision = c.X_owner_shape;
          c = mesh_collider(static_cast<const urdf::Mesh&>(g), link.name, meshes_,
                            "URDF robot '" + urdf_.getName() + "', link '" + link.name + "' <collision>");
          c.X_owner_shape = X_link_collision * c.X_owner_shape;
          break;
        }
        default:
          fail("link '" + link.name + "' <collision>", "only box, cylinder, sphere and mesh geometries are supported");
      }
      const int used = c.kind == CollisionPrimitive::Kind::kBox        ? 3
                       : c.kind == CollisionPrimitive::Kind::kCylinder ? 2
                       : c.kind == CollisionPrimitive::Kind::kSphere   ? 1
                                                                       : 0;
      if (used > 0 && !(c.size.head(used).minCoeff() > 0.0)) {
        fail("link '" + link.name + "' <collision>", "geometry sizes must be > 0 m");
      }
      in_link.push_back(c);
      c.X_owner_shape = X_S_L * c.X_owner_shape;
      out_.segments[segment].shapes.push_back(c);
    }
  }

  void close_segments() {
    for (std::size_t i = 0; i < out_.segments.size(); ++i) {
      Segment& s = out_.segments[i];
      const MassSums& sum = sums_[i];
      if (!(sum.mass > 0.0)) {
        fail("link '" + s.link + "'",
             "the rigid body it starts (with its fixed children) has no mass; moving bodies need a mass > 0 kg");
      }
      s.mass = sum.mass;
      const Eigen::Vector3d p_S_com = sum.first_moment / sum.mass;
      const Eigen::Matrix3d I_com =
          sum.inertia_origin -
          sum.mass * (p_S_com.squaredNorm() * Eigen::Matrix3d::Identity() - p_S_com * p_S_com.transpose());
      Eigen::Matrix3d R_S_com;
      Eigen::Vector3d principal;
      principal_axes(I_com, R_S_com, principal);
      if (!(principal.minCoeff() > 0.0)) {
        fail("link '" + s.link + "' <inertia>", "the inertia of its rigid body must be positive definite");
      }
      s.X_segment_com.linear() = R_S_com;
      s.X_segment_com.translation() = p_S_com;
      s.principal_inertia = principal;
      out_.total_mass += s.mass;
    }
  }

  const urdf::ModelInterface& urdf_;
  const CollisionMeshes& meshes_;
  RobotDescription out_;
  std::vector<MassSums> sums_;
};

}  // namespace

const LinkPlacement& RobotDescription::placement(std::string_view link) const {
  const auto it = links.find(link);
  if (it == links.end()) {
    throw InputError("link '" + std::string(link) + "' is not a link of the robot's URDF");
  }
  return it->second;
}

RobotDescription describe_robot(const urdf::ModelInterface& urdf, const CollisionMeshes& meshes) {
  return Builder(urdf, meshes).build();
}

}  // namespace dcmstress::sim
