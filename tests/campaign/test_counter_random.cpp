// CounterRandom: a pure function of (seed, stream, draw), its uniform and
// normal transforms, and SplitMix64's published first output.

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "dcmstress/campaign/counter_random.hpp"

using dcmstress::campaign::CounterRandom;

TEST_CASE("splitmix64 matches the reference generator's first output", "[random]") {
  // SplitMix64 seeded with 0 first adds the golden increment, then mixes.
  CHECK(dcmstress::campaign::splitmix64_mix(0x9e3779b97f4a7c15ULL) == 0xe220a8397b1dcdafULL);
}

TEST_CASE("a stream depends on seed and stream only, and streams differ", "[random]") {
  CounterRandom a(42, 7), b(42, 7);
  for (int k = 0; k < 100; ++k) REQUIRE(a.next() == b.next());
  std::set<std::uint64_t> firsts;
  for (std::uint64_t seed = 0; seed < 20; ++seed)
    for (std::uint64_t stream = 0; stream < 20; ++stream) firsts.insert(CounterRandom(seed, stream).next());
  CHECK(firsts.size() == 400);
}

TEST_CASE("uniform draws stay in [0, 1) with the right mean and variance", "[random]") {
  CounterRandom r(1, 2);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double u = r.uniform();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n;
  CHECK(mean == Approx(0.5).margin(0.005));
  CHECK(sum2 / n - mean * mean == Approx(1.0 / 12.0).margin(0.002));
  CounterRandom s(3, 4);
  for (int k = 0; k < 1000; ++k) {
    const double v = s.uniform(-2.0, 5.0);
    REQUIRE(v >= -2.0);
    REQUIRE(v < 5.0);
  }
}

TEST_CASE("normal draws have mean 0, variance 1 and normal tails", "[random]") {
  CounterRandom r(9, 0);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  int beyond2 = 0;
  for (int k = 0; k < n; ++k) {
    const double z = r.normal();
    REQUIRE(std::isfinite(z));
    sum += z;
    sum2 += z * z;
    beyond2 += std::abs(z) > 2.0;
  }
  CHECK(sum / n == Approx(0.0).margin(0.01));
  CHECK(sum2 / n == Approx(1.0).margin(0.02));
  CHECK(static_cast<double>(beyond2) / n == Approx(0.0455).margin(0.003));
}
