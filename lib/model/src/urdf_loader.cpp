#include "dcmstress/model/urdf_loader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <system_error>
#include <utility>

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "dcmstress/input_error.hpp"

namespace dcmstress::model {
namespace {

// urdfdom reports why a file does not parse only through console_bridge's
// process-wide output handler. This scoped handler collects the errors of one
// parse; the mutex keeps concurrent model builds from swapping handlers.
class CapturedUrdfErrors : public console_bridge::OutputHandler {
 public:
  CapturedUrdfErrors() : lock_(mutex()) { console_bridge::useOutputHandler(this); }
  ~CapturedUrdfErrors() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedUrdfErrors(const CapturedUrdfErrors&) = delete;
  CapturedUrdfErrors& operator=(const CapturedUrdfErrors&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      text_ += text_.empty() ? text : "; " + text;
    }
  }
  const std::string& text() const { return text_; }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::string text_;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

// Mass properties of one URDF link in its own link frame, validated.
Inertia link_inertia(const urdf::Link& link, const std::string& source) {
  Inertia inertia;
  if (!link.inertial) {
    return inertia;  // massless link
  }
  const urdf::Inertial& in = *link.inertial;
  const std::string where = source + ": link '" + link.name + "': <inertial> ";
  if (!(in.mass > 0.0) || !std::isfinite(in.mass)) {
    std::ostringstream msg;
    msg << where << "mass " << in.mass << " kg is not positive (must be a finite value > 0)";
    throw InputError(msg.str());
  }
  Eigen::Matrix3d I_inertial;
  I_inertial << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I_inertial);
  const Eigen::Vector3d principal = eig.eigenvalues();  // ascending
  if (!I_inertial.allFinite() || !(principal[0] > 0.0)) {
    std::ostringstream msg;
    msg << where << "inertia (ixx " << in.ixx << ", iyy " << in.iyy << ", izz " << in.izz << ", ixy " << in.ixy
        << ", ixz " << in.ixz << ", iyz " << in.iyz << ") kg m^2 is not positive definite"
        << " (smallest principal moment " << principal[0] << "; all must be > 0)";
    throw InputError(msg.str());
  }
  if (principal[0] + principal[1] < principal[2] * (1.0 - 1e-9)) {
    std::ostringstream msg;
    msg << where << "principal moments " << principal[0] << ", " << principal[1] << ", " << principal[2]
        << " kg m^2 violate the triangle inequality (each must be at most the sum of the other two)";
    throw InputError(msg.str());
  }
  const Eigen::Isometry3d X_link_inertial = to_isometry(in.origin);
  inertia.mass = in.mass;
  inertia.p_B_com = X_link_inertial.translation();
  inertia.I_com_B = X_link_inertial.linear() * I_inertial * X_link_inertial.linear().transpose();
  return inertia;
}

// b expressed in the frame of a, placed by X_a_b, added to a (both about their CoMs).
void merge_inertia(Inertia& a, const Inertia& b, const Eigen::Isometry3d& X_a_b) {
  if (b.mass == 0.0) {
    return;
  }
  const double m = a.mass + b.mass;
  const Eigen::Vector3d c_b = X_a_b * b.p_B_com;
  const Eigen::Vector3d c = (a.mass * a.p_B_com + b.mass * c_b) / m;
  const auto shifted = [&c](double mass, const Eigen::Vector3d& ci) {
    const Eigen::Vector3d d = ci - c;
    return (mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose())).eval();
  };
  a.I_com_B = a.I_com_B + shifted(a.mass, a.p_B_com) + X_a_b.linear() * b.I_com_B * X_a_b.linear().transpose() +
              shifted(b.mass, c_b);
  a.p_B_com = c;
  a.mass = m;
}

JointLimits joint_limits(const urdf::Joint& joint, const std::string& source) {
  const std::string where = source + ": joint '" + joint.name + "': ";
  constexpr double inf = std::numeric_limits<double>::infinity();
  JointLimits limits{-inf, inf, inf, inf};
  if (joint.limits) {
    limits.velocity = joint.limits->velocity;
    limits.effort = joint.limits->effort;
    if (joint.type == urdf::Joint::REVOLUTE) {
      limits.lower = joint.limits->lower;
      limits.upper = joint.limits->upper;
    }
  } else if (joint.type == urdf::Joint::REVOLUTE) {
    throw InputError(
        where + "a revolute joint needs a <limit> element (lower, upper in rad, effort in N m, velocity in rad/s)");
  }
  if (!(limits.lower < limits.upper)) {
    std::ostringstream msg;
    msg << where << "<limit> lower " << limits.lower << " rad is not below upper " << limits.upper << " rad";
    throw InputError(msg.str());
  }
  if (!(limits.velocity > 0.0) || !(limits.effort > 0.0)) {
    std::ostringstream msg;
    msg << where << "<limit> velocity " << limits.velocity << " rad/s and effort " << limits.effort
        << " N m must both be > 0";
    throw InputError(msg.str());
  }
  return limits;
}

// Depth-first pre-order walk of the URDF tree that builds the bodies.
class TreeBuilder {
 public:
  TreeBuilder(const urdf::ModelInterface& urdf, std::string source) : urdf_(urdf), source_(std::move(source)) {}

  void add_root(const urdf::Link& root) {
    Body base;
    base.name = root.name;
    base.inertia = link_inertia(root, source_);
    bodies_.push_back(std::move(base));
    frames_.push_back({root.name, 0, Eigen::Isometry3d::Identity()});
    visit_children(root, 0, Eigen::Isometry3d::Identity());
  }

  std::vector<Body> bodies_;
  std::vector<JointLimits> limits_;
  std::vector<Frame> frames_;

 private:
  // X_body_link: placement of `link` in the frame of the body it belongs to.
  void visit_children(const urdf::Link& link, BodyId body, const Eigen::Isometry3d& X_body_link) {
    std::vector<std::string> joint_names;
    for (const auto& joint : link.child_joints) {
      joint_names.push_back(joint->name);
    }
    std::sort(joint_names.begin(), joint_names.end());
    for (const auto& joint_name : joint_names) {
      const auto joint = urdf_.getJoint(joint_name);
      const auto child = urdf_.getLink(joint->child_link_name);
      const Eigen::Isometry3d X_body_joint = X_body_link * to_isometry(joint->parent_to_joint_origin_transform);
      switch (joint->type) {
        case urdf::Joint::FIXED: {
          merge_inertia(bodies_[body].inertia, link_inertia(*child, source_), X_body_joint);
          frames_.push_back({child->name, body, X_body_joint});
          visit_children(*child, body, X_body_joint);
          break;
        }
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: {
          const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
          if (!(axis.norm() > 1e-9)) {
            throw InputError(source_ + ": joint '" + joint->name + "': <axis> is zero (must be a nonzero vector)");
          }
          Body b;
          b.name = child->name;
          b.joint_name = joint->name;
          b.parent = body;
          b.X_parent_joint = X_body_joint;
          b.axis_B = axis.normalized();
          b.inertia = link_inertia(*child, source_);
          limits_.push_back(joint_limits(*joint, source_));
          bodies_.push_back(std::move(b));
          const BodyId id = bodies_.size() - 1;
          frames_.push_back({child->name, id, Eigen::Isometry3d::Identity()});
          visit_children(*child, id, Eigen::Isometry3d::Identity());
          break;
        }
        default:
          throw InputError(source_ + ": joint '" + joint->name +
                           "': type not supported (allowed: revolute, continuous, fixed)");
      }
    }
  }

  const urdf::ModelInterface& urdf_;
  std::string source_;
};

// "source:line" of the element urdfdom's message names ("... for Link [l_foot]"), else "source".
std::string located(const std::string& source, const std::string& xml, const std::string& message) {
  for (const char* kind : {"Link [", "link [", "Joint [", "joint ["}) {
    const std::size_t at = message.find(kind);
    if (at == std::string::npos) continue;
    const std::size_t start = at + std::char_traits<char>::length(kind);
    const std::size_t end = message.find(']', start);
    if (end == std::string::npos) continue;
    const std::string element = kind[0] == 'L' || kind[0] == 'l' ? "<link" : "<joint";
    const std::string name = "name=\"" + message.substr(start, end - start) + "\"";
    for (std::size_t tag = xml.find(element); tag != std::string::npos; tag = xml.find(element, tag + 1)) {
      const std::size_t close = xml.find('>', tag);
      if (close != std::string::npos && xml.substr(tag, close - tag).find(name) != std::string::npos)
        return source + ":" + std::to_string(1 + std::count(xml.begin(), xml.begin() + static_cast<long>(tag), '\n'));
    }
  }
  return source;
}

// Builds the model from what urdfdom parsed, or throws naming `source`. An
// error urdfdom logged is an error even when it returned a model (it drops
// a <collision> or <visual> whose <origin> or <geometry> it cannot read).
Model build(const urdf::ModelInterfaceSharedPtr& urdf, const std::string& urdf_errors, const std::string& source,
            const std::string& xml, std::span<const FrameSpec> frames) {
  if (!urdf) {
    throw InputError(located(source, xml, urdf_errors) +
                     ": not a valid URDF: " + (urdf_errors.empty() ? std::string("urdfdom rejected it") : urdf_errors));
  }
  if (!urdf_errors.empty()) throw InputError(located(source, xml, urdf_errors) + ": urdfdom: " + urdf_errors);
  TreeBuilder tree(*urdf, source);
  tree.add_root(*urdf->getRoot());
  if (!(tree.bodies_.size() > 1)) {
    throw InputError(source + ": the robot has no revolute or continuous joint");
  }
  double mass = 0.0;
  for (const auto& body : tree.bodies_) {
    mass += body.inertia.mass;
  }
  if (!(mass > 0.0)) {
    throw InputError(source + ": no link has an <inertial> mass (the total mass must be > 0)");
  }
  Model model(urdf->getName(), std::move(tree.bodies_), std::move(tree.limits_), std::move(tree.frames_));
  if (frames.empty()) {
    return model;
  }
  return add_frames(model, frames, source);
}

}  // namespace

Model build_model_from_xml(const std::string& urdf_xml, const std::string& source, std::span<const FrameSpec> frames) {
  CapturedUrdfErrors errors;
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(urdf_xml);
  return build(urdf, errors.text(), source, urdf_xml, frames);
}

Model build_model(const std::filesystem::path& urdf_file, std::span<const FrameSpec> frames) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(urdf_file, ec)) {
    throw InputError(urdf_file.string() + ": no such URDF file");
  }
  std::ifstream in(urdf_file, std::ios::binary);
  std::ostringstream xml;
  xml << in.rdbuf();
  return build_model_from_xml(xml.str(), urdf_file.string(), frames);
}

}  // namespace dcmstress::model
