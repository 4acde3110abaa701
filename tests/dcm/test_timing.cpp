#include <catch2/catch.hpp>

#include "dcmstress/dcm/timing.hpp"
#include "example_plan.hpp"

using namespace dcmstress::dcm;

TEST_CASE("phase coefficients match the example of docs/equations.md") {
  const PhaseCoefficients c(test::example_timing());
  CHECK(c.b() == Approx(std::sqrt(0.85 / 9.81)).epsilon(1e-14));
  CHECK(c.alpha_ds0() == Approx(0.27426).margin(5e-6));
  CHECK(c.beta_ds0() == Approx(0.21884).margin(5e-6));
  CHECK(c.gamma_ds0() == Approx(0.50690).margin(5e-6));
  CHECK(c.gamma_ss0() == Approx(0.13024).margin(5e-6));
}

TEST_CASE("alpha + beta + gamma = 1, each in [0, 1], over the double support") {
  for (const Timing timing : {test::example_timing(), Timing{0.5, 0.1, 0.88}, Timing{0.3, 1.5, 0.6}}) {
    const PhaseCoefficients c(timing);
    for (int k = 0; k <= 1000; ++k) {
      const double t = timing.t_ds * k / 1000.0;
      const double a = c.alpha_ds(t);
      const double b = c.beta_ds(t);
      const double g = c.gamma_ds(t);
      CHECK(a + b + g == Approx(1.0).margin(1e-14));
      CHECK(a >= -1e-15);
      CHECK(b >= -1e-15);
      CHECK(g >= 0.0);
      CHECK(a <= 1.0);
      CHECK(b <= 1.0);
      CHECK(g <= 1.0);
    }
    CHECK(c.alpha_ds(timing.t_ds) == Approx(0.0).margin(1e-15));
    CHECK(c.beta_ds(timing.t_ds) == Approx(0.0).margin(1e-15));
    CHECK(c.gamma_ss(timing.t_ss) == 1.0);
  }
}

TEST_CASE("invalid timing is rejected with the field name") {
  CHECK_THROWS_WITH(PhaseCoefficients(Timing{-0.1, 0.2, 0.85}), Catch::Contains("t_ss"));
  CHECK_THROWS_WITH(PhaseCoefficients(Timing{0.6, 0.0, 0.85}), Catch::Contains("t_ds"));
  CHECK_THROWS_WITH(PhaseCoefficients(Timing{0.6, 0.2, std::nan("")}), Catch::Contains("dz"));
}
