#pragma once
/// @file
/// The indicators only a whole-body engine gives (episode_result.hpp): the
/// peak joint torque as a fraction of its limit, the mechanical work of the
/// joints, the largest torso tilt and the smallest CoP margin: how far the
/// centre of pressure of the whole ground reaction lies inside the support
/// polygon (the convex hull of the soles in contact).

#include <array>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "dcmstress/control/walking_controller.hpp"
#include "dcmstress/episode/episode_result.hpp"
#include "dcmstress/robot/robot_assets.hpp"
#include "dcmstress/sim/robot_state.hpp"

namespace dcmstress::episode {

class BodyMeter {
 public:
  /// The robot's effort limits, foot polygons and weight.
  explicit BodyMeter(const robot::RobotAssets& robot);

  /// One tick: the controller's log (measured torso and sole frames), the
  /// sensed state, the commanded torques tau (n), held for dt (s).
  /// Allocation-free.
  void tick(const control::TickLog& log, const sim::RobotState& state, const Eigen::VectorXd& tau, double dt);

  /// Writes the indicators measured so far into the result.
  void finish(EpisodeResult& result) const;

 private:
  Eigen::VectorXd effort_;                              // N m, per joint
  std::array<std::vector<Eigen::Vector2d>, 2> sole_;    // m, left and right polygon in its sole frame
  std::array<std::vector<Eigen::Vector2d>, 2> sole_W_;  // m, the same in W (xy), each tick
  double min_contact_ = 0.0;                            // N, the normal force that puts a foot in the support
  double min_load_ = 0.0;                               // N, the total normal force that makes a CoP count
  double peak_torque_fraction_ = 0.0;
  double work_ = 0.0;                     // J
  double max_tilt_ = 0.0;                 // rad
  std::optional<double> min_cop_margin_;  // m
};

/// m, the signed distance of p to the boundary of the convex hull of the
/// polygons a and b (each convex, counter-clockwise; b may be empty): > 0
/// inside, minus the distance to the hull outside. Inside it is the minimum
/// over directions u of max_v u.(v - p), taken over the edge normals of a
/// and b and the normals of every line from a vertex of a to one of b, a set
/// that holds the hull's edge normals; outside, the distance to the nearest
/// of those edges and lines, which include the hull's edges. Allocation-free.
double hull_margin(std::span<const Eigen::Vector2d> a, std::span<const Eigen::Vector2d> b,
                   const Eigen::Vector2d& p) noexcept;

}  // namespace dcmstress::episode
