#include <catch2/catch.hpp>

#include <random>

#include "dcmstress/control/quintic.hpp"

using dcmstress::control::Quintic;
using dcmstress::control::Sample;

TEST_CASE("quintic meets both boundary samples", "[quintic]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    Sample<3> from, to;
    for (int k = 0; k < 3; ++k) {
      from.p[k] = u(rng);
      from.v[k] = u(rng);
      from.a[k] = u(rng);
      to.p[k] = u(rng);
      to.v[k] = u(rng);
      to.a[k] = u(rng);
    }
    const double T = 0.2 + std::abs(u(rng));
    const Quintic<3> q(from, to, T);
    const Sample<3> s0 = q(0.0), s1 = q(T);
    CHECK((s0.p - from.p).norm() < 1e-12);
    CHECK((s0.v - from.v).norm() < 1e-12);
    CHECK((s0.a - from.a).norm() < 1e-12);
    CHECK((s1.p - to.p).norm() < 1e-9);
    CHECK((s1.v - to.v).norm() < 1e-9);
    CHECK((s1.a - to.a).norm() < 1e-9);
  }
}

TEST_CASE("quintic derivatives agree with central differences", "[quintic]") {
  Sample<1> from, to;
  from.p << 0.3;
  from.v << -1.0;
  from.a << 2.0;
  to.p << 1.1;
  to.v << 0.5;
  to.a << -3.0;
  const Quintic<1> q(from, to, 0.7);
  const double h = 1e-6;
  for (double t = 0.05; t < 0.7; t += 0.1) {
    const double dp = (q(t + h).p[0] - q(t - h).p[0]) / (2 * h);
    const double dv = (q(t + h).v[0] - q(t - h).v[0]) / (2 * h);
    CHECK(q(t).v[0] == Approx(dp).margin(1e-6));
    CHECK(q(t).a[0] == Approx(dv).margin(1e-6));
  }
}

TEST_CASE("quintic clamps time to its interval", "[quintic]") {
  Sample<1> from, to;
  to.p << 1.0;
  const Quintic<1> q(from, to, 0.5);
  CHECK(q(-1.0).p[0] == 0.0);
  CHECK(q(2.0).p[0] == Approx(1.0));
}
