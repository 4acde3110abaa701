#include "dcmstress/dcm/footstep_plan.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace dcmstress::dcm {

Eigen::Matrix2d yaw_rotation(double yaw) noexcept {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

FootstepPlan::FootstepPlan(std::size_t capacity) : capacity_(capacity) { steps_.reserve(capacity); }

FootstepPlan::FootstepPlan(const FootstepPlan& other) : FootstepPlan(other.capacity_) {
  steps_.assign(other.steps_.begin(), other.steps_.end());
}

FootstepPlan& FootstepPlan::operator=(const FootstepPlan& other) {
  if (this != &other) {
    capacity_ = other.capacity_;
    steps_.reserve(capacity_);
    steps_.assign(other.steps_.begin(), other.steps_.end());
  }
  return *this;
}

void FootstepPlan::push_back(const Footstep& footstep) {
  if (steps_.size() == capacity_) {
    throw std::length_error("FootstepPlan::push_back: the plan is full (capacity " + std::to_string(capacity_) + ")");
  }
  steps_.push_back(footstep);
}

void FootstepPlan::assign(const FootstepPlan& other) {
  if (other.size() > capacity_) {
    throw std::length_error("FootstepPlan::assign: " + std::to_string(other.size()) +
                            " footsteps exceed the capacity " + std::to_string(capacity_));
  }
  steps_.resize(other.size());
  std::copy(other.steps_.begin(), other.steps_.end(), steps_.begin());
}

void FootstepPlan::replace(std::size_t k, const Footstep& footstep) noexcept {
  assert(k < steps_.size());
  steps_[k] = footstep;
}

void FootstepPlan::translate_from(std::size_t first, const Eigen::Vector2d& d_W) noexcept {
  for (std::size_t k = first; k < steps_.size(); ++k) {
    steps_[k].p_W.head<2>() += d_W;
  }
}

void land_footstep(FootstepPlan& plan, std::size_t k, const Eigen::Vector3d& p_W_touchdown) noexcept {
  assert(k < plan.size());
  const Eigen::Vector2d d_W = (p_W_touchdown - plan[k].p_W).head<2>();
  Footstep landed = plan[k];
  landed.p_W = p_W_touchdown;
  plan.replace(k, landed);
  plan.translate_from(k + 1, d_W);
}

}  // namespace dcmstress::dcm
