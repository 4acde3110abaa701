#pragma once
/// @file
/// What the soles do on an unseen ground: how far a loaded sole slides, and
/// when the foot landing on each footstep first bears weight (every footstep,
/// so that runs sharing a prefix need not know which one matters).

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "dcmstress/dcm/footstep_plan.hpp"
#include "dcmstress/dcm/phase.hpp"
#include "dcmstress/episode/episode_result.hpp"
#include "dcmstress/sim/robot_state.hpp"

namespace dcmstress::episode {

class FootMeter {
 public:
  /// `loaded` N: the normal force from which a sole counts as loaded (it slides
  /// if it moves in xy while loaded); `touchdown` N: the normal force that makes
  /// a foot landed; `footsteps`: the plan's size.
  FootMeter(double loaded, double touchdown, std::size_t footsteps);

  /// One tick at episode time t (s): the controller's phase, its plan (the
  /// sides of the footsteps), the soles' positions and the sensed contacts.
  /// Allocation-free.
  void tick(double t, const dcm::Phase& phase, const dcm::FootstepPlan& plan,
            const std::array<Eigen::Vector3d, 2>& p_W_sole, const sim::RobotState& state) noexcept;

  /// m, the largest xy travel of a sole since it became loaded, while it stayed loaded.
  double max_slip() const noexcept { return max_slip_; }
  /// s, episode time the foot landing on footstep k first bore `touchdown` N
  /// after its lift-off (in the single support of step k - 1 or the double
  /// support after it); none if it did not (yet).
  std::optional<double> t_contact(std::size_t k) const noexcept {
    return k < t_contact_.size() ? t_contact_[k] : std::nullopt;
  }

 private:
  double loaded_force_, touchdown_force_;
  std::array<bool, 2> loaded_{false, false};
  std::array<Eigen::Vector2d, 2> anchor_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  double max_slip_ = 0.0;
  std::size_t swing_step_ = 0;  // the step whose swing is timed
  bool lifted_ = false;         // its swing foot has come off the ground
  std::vector<std::optional<double>> t_contact_;
};

/// s, how much earlier than scheduled the footstep landed: its scheduled
/// touchdown (the record of the controller's touchdown) minus t_contact; none
/// without either.
std::optional<double> touchdown_advance(const EpisodeResult& result, std::size_t footstep,
                                        std::optional<double> t_contact) noexcept;

}  // namespace dcmstress::episode
