#pragma once
/// @file
/// Per-foot arrays in lib/control are indexed 0 = left, 1 = right.

#include "dcmstress/dcm/footstep_plan.hpp"

namespace dcmstress::control {

inline constexpr int side_index(dcm::Side side) noexcept { return side == dcm::Side::Left ? 0 : 1; }

}  // namespace dcmstress::control
