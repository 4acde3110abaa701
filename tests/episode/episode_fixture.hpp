#pragma once
/// @file
/// Shared by the episode tests: TORO loaded once per test executable.

#include "dcmstress/robot/robot_assets.hpp"

namespace dcmstress::test {

inline const robot::RobotAssets& toro() {
  static const robot::RobotAssets assets = robot::load_robot_assets("robots/toro");
  return assets;
}

}  // namespace dcmstress::test
