#pragma once
// Ground contacts read from Bullet's contact manifolds after each substep and
// summed over one step: foot wrenches and centres of pressure, and whether a
// link other than a foot touches the ground.

#include <vector>

#include <Eigen/Core>

#include "dcmstress/sim/robot_state.hpp"

class btCollisionDispatcher;
class btCollisionObject;

namespace dcmstress::sim {

class ContactSensor {
 public:
  /// `foot_of_segment[s]`: index of the foot that segment s belongs to, -1 if none.
  ContactSensor(std::vector<int> foot_of_segment, int num_feet);

  /// Clears the sums of the previous step.
  void begin_step();

  /// Adds the contact impulses of the substep just solved (and counts its
  /// points). Returns the segment
  /// of a non-foot link touching the ground, -1 if there is none.
  int accumulate(const btCollisionDispatcher& dispatcher, const btCollisionObject& ground);

  /// Mean wrenches over a step of `dt` seconds; torques about `p_W_foot[f]`.
  void finish(double dt, const std::vector<Eigen::Vector3d>& p_W_foot, std::vector<FootContact>& feet) const;

 private:
  struct Sums {
    Eigen::Vector3d impulse_W = Eigen::Vector3d::Zero();   // Ns
    Eigen::Vector3d moment_W_o = Eigen::Vector3d::Zero();  // Nms about the world origin
    double normal_impulse = 0.0;                           // Ns
    int points_last_substep = 0;
    Eigen::Vector3d normal_weighted_point = Eigen::Vector3d::Zero();  // Ns m
  };
  std::vector<int> foot_of_segment_;
  std::vector<Sums> sums_;
};

}  // namespace dcmstress::sim
