#pragma once
/// @file
/// lib/campaign's name for the counter-based random stream of lib/common
/// (dcmstress/counter_random.hpp), which layers below the campaign use too.

#include "dcmstress/counter_random.hpp"

namespace dcmstress::campaign {

using dcmstress::CounterRandom;
using dcmstress::splitmix64_mix;

}  // namespace dcmstress::campaign
