#pragma once
/// @file
/// A counter-based random stream: draw k of stream (seed, stream) is a pure
/// function of the three numbers (SplitMix64's finaliser over a key made of
/// seed and stream, plus k times the golden-ratio increment). Campaign
/// episodes draw from the stream of their index, so a draw never depends on
/// which thread, shard or rank ran the episode, or in which order. The
/// uniform and normal transforms are written here (std:: distributions are
/// implementation-defined); they use only IEEE arithmetic and std::log,
/// std::sqrt, std::cos.

#include <cmath>
#include <cstdint>
#include <numbers>

namespace dcmstress {

/// SplitMix64's output function (Steele, Lea, Flood 2014): a bijective mix of 64 bits.
inline std::uint64_t splitmix64_mix(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class CounterRandom {
 public:
  CounterRandom(std::uint64_t seed, std::uint64_t stream) noexcept
      : key_(splitmix64_mix(splitmix64_mix(seed + kGolden) ^ (stream * kGolden + 1))) {}

  /// The next 64 random bits.
  std::uint64_t next() noexcept {
    ++counter_;
    return splitmix64_mix(key_ + counter_ * kGolden);
  }
  /// Uniform in [0, 1), 53 bits.
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lower, upper).
  double uniform(double lower, double upper) noexcept { return lower + (upper - lower) * uniform(); }
  /// Standard normal (Box-Muller, the cosine branch; two draws per value).
  double normal() noexcept {
    const double u1 = 1.0 - uniform();  // (0, 1]: the logarithm stays finite
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  static constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;  ///< 2^64 / golden ratio

  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};

}  // namespace dcmstress
