#pragma once
/// @file
/// A robot (any URDF tree of revolute joints on a floating base) in a
/// whole-body physics engine, SimConfig::engine. The engines stay behind this
/// interface: only Eigen types.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dcmstress/sim/fall.hpp"
#include "dcmstress/sim/perturbation.hpp"
#include "dcmstress/sim/robot_state.hpp"
#include "dcmstress/sim/sim_config.hpp"
#include "dcmstress/sim/world.hpp"

namespace urdf {
class ModelInterface;
}

namespace dcmstress::sim {

/// One robot in a static world (by default a flat rigid ground at z = 0).
/// Every reset() builds a fresh engine world, so a reset equals a fresh start
/// and equal inputs give bit-identical trajectories.
class Simulator {
 public:
  /// Converts the URDF (fixed joints lumped, inertias diagonalised), changes
  /// its masses by `error` and builds `world` with the robot at q = zero
  /// joints, base at the world origin.
  /// @throws dcmstress::InputError if the URDF or the config cannot be
  ///         represented (joint types, missing masses or effort limits, mesh
  ///         collisions without vertices in config.meshes or without volume,
  ///         unknown or malformed foot links, bad step settings), or a field
  ///         of `world` or `error` is out of range (world.hpp).
  Simulator(const urdf::ModelInterface& urdf, SimConfig config, World world = {}, BodyError error = {});
  ~Simulator();
  Simulator(Simulator&&) noexcept;
  Simulator& operator=(Simulator&&) noexcept;

  /// Moving joints in the shared joint order (depth-first from the root,
  /// child joints sorted by name).
  const std::vector<std::string>& joint_names() const;
  int num_joints() const;
  const SimConfig& config() const;
  const World& world() const;
  /// The simulated robot's mass, BodyError included.
  double total_mass() const;  // kg

  /// A fresh world with the state q0 (7 + n), v0 (6 + n); time, torques,
  /// perturbations and the fall record are cleared.
  void reset(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0);

  /// Joint torques [Nm] (n), clamped to the URDF effort limits, held over
  /// every following step until set again.
  void set_joint_torques(const Eigen::VectorXd& tau);
  /// The torques after clamping.
  const Eigen::VectorXd& joint_torques() const;

  /// Queues an external force. @throws dcmstress::InputError for an unknown
  /// link or a duration that is not positive.
  void add_link_force(const LinkForce& force);

  /// Advances by config().dt and runs the fall detection.
  void step();

  RobotState sense() const;
  double time() const;  // s

  /// Pose of a URDF link frame in the world. @throws dcmstress::InputError
  /// for an unknown link.
  Eigen::Isometry3d link_pose(std::string_view link) const;
  Eigen::Vector3d p_W_com() const;            // m
  Eigen::Vector3d linear_momentum_W() const;  // Ns

  /// The first fall since reset, if any.
  const std::optional<Fall>& fall() const;

  /// Steps since reset in which the contact solver fell back to another
  /// (Bullet: the MLCP (Dantzig) solver to sequential impulses; always 0 for
  /// kSequentialImpulse).
  int solver_fallbacks() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dcmstress::sim
