#pragma once
/// @file
/// The random streams of an episode's world and sensors: one per purpose, keyed by the
/// episode's seed salted with the purpose's name, so that turning one purpose on leaves the
/// draws of the others unchanged and none meets the campaign's parameter stream.

#include <cstdint>
#include <string_view>

#include "dcmstress/counter_random.hpp"

namespace dcmstress::episode {

/// The 64-bit FNV-1a hash of a name.
constexpr std::uint64_t fnv1a(std::string_view name) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

/// The stream of `purpose` (a key such as "ground.roughness") for an episode's seed and stream.
inline CounterRandom purpose_stream(std::uint64_t seed, std::uint64_t stream, std::string_view purpose) noexcept {
  return CounterRandom(splitmix64_mix(seed ^ fnv1a(purpose)), stream);
}

}  // namespace dcmstress::episode
