#include "foot_meter.hpp"

#include <algorithm>

#include "dcmstress/control/side.hpp"

namespace dcmstress::episode {

FootMeter::FootMeter(double loaded, double touchdown, std::size_t footsteps)
    : loaded_force_(loaded), touchdown_force_(touchdown), t_contact_(footsteps) {}

void FootMeter::tick(double t, const dcm::Phase& phase, const dcm::FootstepPlan& plan,
                     const std::array<Eigen::Vector3d, 2>& p_W_sole, const sim::RobotState& state) noexcept {
  for (std::size_t i = 0; i < 2; ++i) {
    const double f_z = state.feet[i].f_W.z();
    const Eigen::Vector2d p = p_W_sole[i].head<2>();
    if (f_z < loaded_force_) {
      loaded_[i] = false;
    } else if (!loaded_[i]) {
      loaded_[i] = true;
      anchor_[i] = p;
    } else {
      max_slip_ = std::max(max_slip_, (p - anchor_[i]).norm());
    }
  }
  // The foot landing on footstep k swings in the single support of step k - 1.
  const std::size_t k = phase.step + 1;
  if (phase.step != swing_step_) {
    swing_step_ = phase.step;
    lifted_ = false;
  }
  if (k >= t_contact_.size() || k >= plan.size() || t_contact_[k]) return;
  const double f_z = state.feet[static_cast<std::size_t>(control::side_index(plan[k].side))].f_W.z();
  if (phase.support == dcm::Support::Single && f_z <= touchdown_force_) lifted_ = true;
  if (lifted_ && f_z > touchdown_force_) t_contact_[k] = t;
}

std::optional<double> touchdown_advance(const EpisodeResult& result, std::size_t footstep,
                                        std::optional<double> t_contact) noexcept {
  if (!t_contact) return std::nullopt;
  for (const TouchdownRecord& td : result.touchdowns)
    if (td.footstep == footstep) return td.t - *t_contact;
  return std::nullopt;
}

}  // namespace dcmstress::episode
