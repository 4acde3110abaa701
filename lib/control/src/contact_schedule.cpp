#include "dcmstress/control/contact_schedule.hpp"

#include <algorithm>

#include "dcmstress/control/side.hpp"

namespace dcmstress::control {

const ContactState& ContactSchedule::update(const dcm::Phase& phase, const dcm::FootstepPlan& plan,
                                            const std::array<double, 2>& normal_force) {
  const bool new_phase = !have_last_ || last_phase_.step != phase.step || last_phase_.support != phase.support;
  last_phase_ = phase;
  have_last_ = true;
  state_ = ContactState{};

  if (new_phase && phase.support == dcm::Support::Double) {
    // Step 0 starts from standing: its "landing" foot is already on the ground.
    landed_ = phase.step == 0;
    landed_at_ = -config_.ramp_time;
  }
  if (phase.support == dcm::Support::Single) {
    const int swing = 1 - side_index(plan[phase.step].side);
    state_.share_limit[swing] = 0.0;
    state_.swing_task[swing] = true;
    return state_;
  }

  const bool before_walk = phase.t < 0.0;
  const bool final_ds = phase.step + 2 >= plan.size();
  if (before_walk || (final_ds && phase.t >= timing_.t_ds)) return state_;

  const int lifting = side_index(plan[phase.step].side);
  const int landing = side_index(plan[phase.step + 1].side);
  if (!landed_ && normal_force[landing] > config_.touchdown_force) {
    landed_ = true;
    landed_at_ = phase.t;
  }
  if (!landed_) {
    state_.share_limit[landing] = 0.0;
    state_.swing_task[landing] = true;
    return state_;
  }
  const double ramp = config_.ramp_time;
  state_.share_limit[landing] = std::clamp((phase.t - landed_at_) / ramp, 0.0, 1.0);
  if (!final_ds) state_.share_limit[lifting] = std::clamp((timing_.t_ds - phase.t) / ramp, 0.0, 1.0);
  if (state_.share_limit[landing] + state_.share_limit[lifting] <= 0.0) state_.share_limit[lifting] = 1.0;
  return state_;
}

}  // namespace dcmstress::control
