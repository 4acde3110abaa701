#pragma once
/// @file
/// What the controller measures of the simulated robot ([sensing]): the true
/// state a whole number of ticks old plus white noise on the joint angles and
/// velocities and on the base orientation, angular rate and linear velocity.
/// The foot forces are delayed, not noised; the base position and the time
/// are the delayed truth. Each channel draws from its own stream of the
/// episode's seed, so turning one on leaves the others' draws unchanged.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dcmstress/counter_random.hpp"
#include "dcmstress/episode/episode_spec.hpp"
#include "dcmstress/sim/robot_state.hpp"

namespace dcmstress::episode {

/// The latency in control ticks of dt (s).
/// @throws dcmstress::InputError when it is not a whole number of ticks.
std::size_t latency_ticks(const Sensing& sensing, double dt);

class SensorModel {
 public:
  /// Delays by latency_ticks(sensing, dt); before that many states have been
  /// observed, it returns `first` (the state the robot starts from).
  /// @throws dcmstress::InputError as latency_ticks.
  SensorModel(const Sensing& sensing, std::uint64_t seed, std::uint64_t stream, double dt,
              const sim::RobotState& first);

  /// Whether it changes anything: a latency or some noise.
  bool active() const noexcept { return active_; }

  /// The measured state for the true state of this tick. Allocation-free when
  /// every state has the sizes of `first`.
  const sim::RobotState& observe(const sim::RobotState& truth);

 private:
  Sensing sd_;
  bool active_;
  std::vector<sim::RobotState> ring_;  // the last ticks + 1 true states
  std::size_t head_ = 0;               // the slot the next truth goes to
  sim::RobotState out_;
  std::array<CounterRandom, 5> streams_;  // joint q, joint v, base rotation, base rate, base velocity
};

}  // namespace dcmstress::episode
