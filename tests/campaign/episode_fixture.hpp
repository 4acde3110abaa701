#pragma once
/// @file
/// Shared by the episode tests: TORO loaded once per test executable.

#include "dcmstress/campaign/robot_assets.hpp"

namespace dcmstress::test {

inline const campaign::RobotAssets& toro() {
  static const campaign::RobotAssets assets = campaign::load_robot_assets("robots/toro");
  return assets;
}

}  // namespace dcmstress::test
