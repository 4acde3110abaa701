#pragma once
/// @file
/// What `dcmstress robot check` runs beyond reading a robot folder: the
/// robot converted for the simulator (Bullet's Featherstone engine, the one
/// engine of this build) and a standing second under the walking controller
/// in its nominal stance, as every episode starts.

#include <string>

#include "dcmstress/robot/robot_assets.hpp"

namespace dcmstress::episode {

/// s, how long the robot must stand.
inline constexpr double kStandingTrialTime = 1.0;

/// Runs the standing second; one line saying what it did ("  stood 1 s in Bullet, ...").
/// @throws dcmstress::InputError naming the robot folder if the simulator
///   cannot use the robot, or it falls or drifts off its DCM bound.
std::string standing_trial(const robot::RobotAssets& robot);

}  // namespace dcmstress::episode
