#pragma once
/// @file
/// Which foot carries load, and how much at most, around lift-off and
/// touchdown. Touchdown is confirmed by the measured normal force, not by the
/// clock alone.
///
/// - Single support of step i: the stance foot (footstep i) carries all; the
///   other foot follows the swing task.
/// - Double support of step i: the landed foot (footstep i+1) keeps its swing
///   task until its normal force exceeds the touchdown threshold, then its
///   share limit ramps from 0 to 1 over ramp_time. The foot that lifts next
///   (footstep i) ramps from 1 to 0 over the last ramp_time of the phase, once
///   the other foot has landed; in the final double support it keeps its
///   load. Before the walk and at rest both feet carry load.

#include <array>

#include "dcmstress/control/controller_config.hpp"
#include "dcmstress/dcm/footstep_plan.hpp"
#include "dcmstress/dcm/phase.hpp"

namespace dcmstress::control {

struct ContactState {
  std::array<double, 2> share_limit{1.0, 1.0};   ///< left, right: 0 (no load) .. 1
  std::array<bool, 2> swing_task{false, false};  ///< left, right: follows the swing reference
};

class ContactSchedule {
 public:
  ContactSchedule(const ContactConfig& config, const dcm::Timing& timing) noexcept : config_(config), timing_(timing) {}

  /// normal_force: measured normal force of the left and right foot, N.
  /// Allocation-free; calls come with increasing time.
  const ContactState& update(const dcm::Phase& phase, const dcm::FootstepPlan& plan,
                             const std::array<double, 2>& normal_force);

 private:
  ContactConfig config_;
  dcm::Timing timing_;
  dcm::Phase last_phase_;
  bool have_last_ = false;
  double landed_at_ = 0.0;  ///< s, local DS time at which the landing foot touched down
  bool landed_ = false;
  ContactState state_;
};

}  // namespace dcmstress::control
