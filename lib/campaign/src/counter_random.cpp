#include "dcmstress/campaign/counter_random.hpp"

#include <cmath>
#include <numbers>

namespace dcmstress::campaign {
namespace {

constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;

}  // namespace

std::uint64_t splitmix64_mix(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

CounterRandom::CounterRandom(std::uint64_t seed, std::uint64_t stream) noexcept
    : key_(splitmix64_mix(splitmix64_mix(seed + kGolden) ^ (stream * kGolden + 1))) {}

std::uint64_t CounterRandom::next() noexcept {
  ++counter_;
  return splitmix64_mix(key_ + counter_ * kGolden);
}

double CounterRandom::uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double CounterRandom::normal() noexcept {
  const double u1 = 1.0 - uniform();  // (0, 1]: the logarithm stays finite
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace dcmstress::campaign
