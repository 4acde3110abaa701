#pragma once
/// @file
/// The robot model: an immutable kinematic tree with a floating base, built
/// once from URDF (urdf_loader.hpp) and shared by every Data workspace.
///
/// Conventions (fixed, shared with lib/sim and lib/control):
/// - Bodies are the URDF links that a moving joint (revolute, continuous)
///   connects, plus the root link (the floating base); a link attached by a
///   fixed joint is merged into its parent body (its inertia added, its frame
///   kept as a Frame).
/// - Body and joint order: depth-first pre-order from the root, visiting a
///   link's child joints sorted by name (std::string operator<). Body 0 is the
///   base; body k + 1 is moved by joint k.
/// - q (size 7 + n): [p_W_base (3), quaternion of R_W_base (qx, qy, qz, qw),
///   joint positions (n)]; the base frame is the root LINK frame.
/// - v (size 6 + n): [linear velocity of the base origin in W (3), angular
///   velocity of the base in W (3), joint velocities (n)]. Generalized forces
///   have the layout of v, so that power = tau . v.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dcmstress::model {

/// Index of a body in Model::bodies().
using BodyId = std::size_t;
/// Index of a frame in Model::frames().
using FrameId = std::size_t;

/// Limits of one joint, from the URDF <limit> element. A continuous joint has
/// infinite position limits.
struct JointLimits {
  double lower = 0.0;     ///< rad
  double upper = 0.0;     ///< rad
  double velocity = 0.0;  ///< rad/s, maximal |qdot|
  double effort = 0.0;    ///< N m, maximal |tau|
};

/// Mass properties of a rigid body, in its body frame.
struct Inertia {
  double mass = 0.0;                                  ///< kg
  Eigen::Vector3d p_B_com = Eigen::Vector3d::Zero();  ///< m, centre of mass in the body frame
  Eigen::Matrix3d I_com_B = Eigen::Matrix3d::Zero();  ///< kg m^2, about the CoM, body axes
};

/// One rigid body of the tree. For every body except the base, its frame is
/// its joint frame: X_parent_body(q_j) = X_parent_joint * Rot(axis_B, q_j).
struct Body {
  std::string name;        ///< URDF name of the link that defines the body frame
  std::string joint_name;  ///< URDF name of the moving joint (empty for the base)
  BodyId parent = 0;       ///< parent body (the base is its own parent)
  Eigen::Isometry3d X_parent_joint = Eigen::Isometry3d::Identity();  ///< joint frame in the parent body frame
  Eigen::Vector3d axis_B = Eigen::Vector3d::UnitZ();                 ///< unit joint axis, body (= joint) frame
  Inertia inertia;                                                   ///< including merged fixed links
  double subtree_mass = 0.0;                                         ///< kg, mass of this body and all its descendants
};

/// A named frame fixed to a body: every URDF link, plus the operational
/// frames added at construction (e.g. the sole frames of robot.toml).
struct Frame {
  std::string name;
  BodyId body = 0;
  Eigen::Isometry3d X_body_frame = Eigen::Isometry3d::Identity();
};

/// An operational frame to add to the model: fixed to URDF link `link` with
/// the placement X_link_frame (origin and axes of the frame in the link frame).
struct FrameSpec {
  std::string name;
  std::string link;
  Eigen::Isometry3d X_link_frame = Eigen::Isometry3d::Identity();
};

/// The immutable model. Construct it with build_model() (urdf_loader.hpp).
class Model {
 public:
  /// Assembles a model from bodies already in the joint order (body 0 the
  /// base, parents before children) and its frames; computes the joint
  /// names and subtree masses. Used by the URDF loader.
  Model(std::string name, std::vector<Body> bodies, std::vector<JointLimits> limits, std::vector<Frame> frames);

  const std::string& name() const { return name_; }
  /// Number of moving joints n.
  int n_joints() const { return static_cast<int>(joint_names_.size()); }
  /// Size of q: 7 + n.
  int nq() const { return 7 + n_joints(); }
  /// Size of v and of generalized forces: 6 + n.
  int nv() const { return 6 + n_joints(); }

  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<Frame>& frames() const { return frames_; }
  /// Joint names in the joint order (index k <-> q[7 + k], v[6 + k]).
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  /// Limits in the joint order.
  const std::vector<JointLimits>& joint_limits() const { return limits_; }
  /// kg, sum of all body masses.
  double total_mass() const { return bodies_.front().subtree_mass; }

  /// The frame of that name (URDF link or operational frame), if any.
  std::optional<FrameId> find_frame(std::string_view name) const;
  /// The joint index k of that name, if any.
  std::optional<int> find_joint(std::string_view name) const;

 private:
  std::string name_;
  std::vector<Body> bodies_;
  std::vector<JointLimits> limits_;
  std::vector<Frame> frames_;
  std::vector<std::string> joint_names_;
};

/// A copy of `model` with the operational frames added; `source` names the
/// file the frames come from in error messages.
/// @throws dcmstress::InputError when a frame names a link the model does not
///   have or reuses the name of a link or frame.
Model add_frames(const Model& model, std::span<const FrameSpec> frames, const std::string& source);

}  // namespace dcmstress::model
