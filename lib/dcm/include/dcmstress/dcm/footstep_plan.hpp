#pragma once
/// @file
/// Footstep plans: foot centres (world frame), yaw and side, in a container
/// of fixed capacity so that a controller can edit them in place per tick.
///
/// Index convention (the same as the footstep CSV files):
///   footstep 0      initial position of the foot that swings first,
///   footstep 1      the first stance foot (initial position of the other foot),
///   footstep 2..n-1 the landings, in order.
/// The time line built on it is documented in phase.hpp.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace dcmstress::dcm {

enum class Side { Left, Right };

/// One footstep: sole centre and heading of a foot on the ground.
struct Footstep {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< m, foot centre in the world frame
  double yaw = 0.0;                               ///< rad, heading about world z
  Side side = Side::Left;
};

/// 2x2 rotation of a yaw angle (rad), mapping foot-frame xy to world-frame xy.
Eigen::Matrix2d yaw_rotation(double yaw) noexcept;

/// A sequence of footsteps with a capacity fixed at construction: only
/// construction and push_back() may allocate; every other member is
/// allocation-free.
class FootstepPlan {
 public:
  explicit FootstepPlan(std::size_t capacity);
  /// Copies keep the capacity of the source (and may allocate).
  FootstepPlan(const FootstepPlan& other);
  FootstepPlan& operator=(const FootstepPlan& other);
  FootstepPlan(FootstepPlan&&) noexcept = default;
  FootstepPlan& operator=(FootstepPlan&&) noexcept = default;
  ~FootstepPlan() = default;

  /// @throws std::length_error if the plan is full.
  void push_back(const Footstep& footstep);

  /// Copies another plan into this one without allocating.
  /// @throws std::length_error if other.size() > capacity().
  void assign(const FootstepPlan& other);

  std::size_t size() const noexcept { return steps_.size(); }
  std::size_t capacity() const noexcept { return capacity_; }
  const Footstep& operator[](std::size_t k) const noexcept { return steps_[k]; }

  /// Replaces footstep k (k < size()).
  void replace(std::size_t k, const Footstep& footstep) noexcept;

  /// Moves footsteps first..size()-1 by d_W in the world xy-plane.
  void translate_from(std::size_t first, const Eigen::Vector2d& d_W) noexcept;

 private:
  std::size_t capacity_;
  std::vector<Footstep> steps_;
};

/// Touchdown policy of the project: footstep k becomes the measured landing
/// position p_W_touchdown (yaw and side kept) and every later footstep moves
/// by the same xy displacement, so the rest of the walk keeps its shape
/// relative to the landed foot and further recovery steps can follow.
void land_footstep(FootstepPlan& plan, std::size_t k, const Eigen::Vector3d& p_W_touchdown) noexcept;

}  // namespace dcmstress::dcm
