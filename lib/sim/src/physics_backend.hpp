#pragma once
// What a whole-body physics engine provides to Simulator. Simulator keeps what
// the engines share (the robot description, validation, torque clamping, the
// windows of link forces, fall detection, time); a backend owns its world and
// answers in the shared conventions (robot_state.hpp, robot_description.hpp).

#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dcmstress/sim/robot_state.hpp"
#include "dcmstress/sim/sim_config.hpp"
#include "dcmstress/sim/world.hpp"
#include "robot_description.hpp"

namespace dcmstress::sim {

/// A force on a segment for one substep, at a point given in the world.
struct SegmentForce {
  int segment = 0;
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  // N
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // m
};

class PhysicsBackend {
 public:
  virtual ~PhysicsBackend() = default;

  /// A fresh world with the robot in state q0 (7 + n), v0 (6 + n).
  virtual void reset(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) = 0;

  /// Clears the contact sums of the previous step.
  virtual void begin_step() = 0;

  /// Advances h seconds under joint torques tau [Nm] (already clamped) and
  /// `forces`; returns the segment of a non-foot link touching the ground in
  /// this substep (an obstacle box does not count), -1 if there is none.
  virtual int substep(double h, const Eigen::VectorXd& tau, std::span<const SegmentForce> forces) = 0;

  /// Foot contacts averaged over the step of dt seconds just ended, torques
  /// about p_W_foot[f]; `feet` in the order of SimConfig::foot_links.
  virtual void finish_step(double dt, const std::vector<Eigen::Vector3d>& p_W_foot,
                           std::vector<FootContact>& feet) const = 0;

  /// The segment frame (robot_description.hpp) in the world.
  virtual Eigen::Isometry3d X_W_segment(int segment) const = 0;
  /// The segment's centre of mass in the world.
  virtual Eigen::Vector3d p_W_segment_com(int segment) const = 0;
  /// Total linear momentum in the world [N s].
  virtual Eigen::Vector3d linear_momentum_W() const = 0;

  /// q (7 + n) and v (6 + n) in the shared conventions.
  virtual void read_state(Eigen::VectorXd& q, Eigen::VectorXd& v) const = 0;

  /// Steps since reset in which the contact solver fell back to another.
  virtual int solver_fallbacks() const = 0;
};

/// `foot_of_segment[s]`: the foot segment s belongs to, -1 for none. The
/// backend keeps references to its arguments (the Simulator owns them).
std::unique_ptr<PhysicsBackend> make_bullet_backend(const RobotDescription& robot, const SimConfig& config,
                                                    const World& world, const std::vector<int>& foot_of_segment,
                                                    int num_feet);
std::unique_ptr<PhysicsBackend> make_mujoco_backend(const RobotDescription& robot, const SimConfig& config,
                                                    const World& world, const std::vector<int>& foot_of_segment,
                                                    int num_feet);

}  // namespace dcmstress::sim
