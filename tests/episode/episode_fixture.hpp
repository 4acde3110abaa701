#pragma once
/// @file
/// Shared by the episode tests: TORO from tests/support, loaded once per test executable.

#include "dcmstress/test/toro.hpp"

namespace dcmstress::test {

inline const RobotAssets& toro() { return toro_assets(); }

}  // namespace dcmstress::test
