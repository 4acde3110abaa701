#include "foot_geometry.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>

#include "dcmstress/input_error.hpp"

namespace dcmstress::robot {
namespace {

struct FootBox {
  Eigen::Isometry3d X_foot_box = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  ///< m
};

// Whether the sole point p_foot (foot link frame) is on the box's bottom face.
bool on_bottom_face(const FootBox& box, const Eigen::Vector3d& p_foot) {
  const Eigen::Vector3d p_box = box.X_foot_box.inverse() * p_foot;
  return std::abs(p_box.x()) <= box.half.x() + kFootTolerance && std::abs(p_box.y()) <= box.half.y() + kFootTolerance &&
         std::abs(p_box.z() + box.half.z()) <= kFootTolerance;
}

void check_foot(const urdf::ModelInterface& urdf, const RobotConfig& config, const FootConfig& foot,
                const std::string& key) {
  const std::string where =
      config.file.string() + ": " + key + ".link: the URDF " + config.urdf.string() + " link '" + foot.link + "'";
  const urdf::LinkConstSharedPtr link = urdf.getLink(foot.link);
  if (!link) throw InputError(where + " is missing");
  std::vector<FootBox> boxes;
  for (const urdf::CollisionSharedPtr& collision : link->collision_array) {
    if (!collision || !collision->geometry || collision->geometry->type != urdf::Geometry::BOX) continue;
    const auto& box = static_cast<const urdf::Box&>(*collision->geometry);
    if (!(box.dim.x > 0.0 && box.dim.y > 0.0 && box.dim.z > 0.0) || !std::isfinite(box.dim.x + box.dim.y + box.dim.z)) {
      std::ostringstream msg;
      msg << where << ": <collision> box size " << box.dim.x << " " << box.dim.y << " " << box.dim.z
          << " m (allowed: each > 0; the simulator's foot contact is this box)";
      throw InputError(msg.str());
    }
    FootBox b;
    const urdf::Pose& pose = collision->origin;
    b.X_foot_box.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
    b.X_foot_box.linear() =
        Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z).normalized().matrix();
    b.half = 0.5 * Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
    boxes.push_back(b);
  }
  if (boxes.empty()) throw InputError(where + " has no <collision> box (the simulator's foot contact needs one)");
  for (const Eigen::Vector2d& v : foot.polygon) {
    const Eigen::Vector3d p_foot = foot.sole_offset + Eigen::Vector3d(v.x(), v.y(), 0.0);
    bool held = false;
    for (const FootBox& box : boxes) held = held || on_bottom_face(box, p_foot);
    if (!held) {
      std::ostringstream msg;
      msg << config.file.string() << ": " << key << ".polygon: vertex [" << v.x() << ", " << v.y()
          << "] m (at sole_offset) is not on the bottom face of a <collision> box of link '" << foot.link
          << "' (allowed: within " << kFootTolerance << " m of it)";
      throw InputError(msg.str());
    }
  }
}

}  // namespace

void check_foot_geometry(const urdf::ModelInterface& urdf, const RobotConfig& config) {
  check_foot(urdf, config, config.feet.left, "feet.left");
  check_foot(urdf, config, config.feet.right, "feet.right");
}

}  // namespace dcmstress::robot
