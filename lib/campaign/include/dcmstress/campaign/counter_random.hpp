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

#include <cstdint>

namespace dcmstress::campaign {

/// SplitMix64's output function (Steele, Lea, Flood 2014): a bijective mix of 64 bits.
std::uint64_t splitmix64_mix(std::uint64_t z) noexcept;

class CounterRandom {
 public:
  CounterRandom(std::uint64_t seed, std::uint64_t stream) noexcept;

  /// The next 64 random bits.
  std::uint64_t next() noexcept;
  /// Uniform in [0, 1), 53 bits.
  double uniform() noexcept;
  /// Uniform in [lower, upper).
  double uniform(double lower, double upper) noexcept { return lower + (upper - lower) * uniform(); }
  /// Standard normal (Box-Muller, the cosine branch; two draws per value).
  double normal() noexcept;

 private:
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};

}  // namespace dcmstress::campaign
