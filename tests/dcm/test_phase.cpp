#include <catch2/catch.hpp>

#include "dcmstress/dcm/phase.hpp"
#include "example_plan.hpp"

using namespace dcmstress::dcm;

TEST_CASE("the time line: initial DS, steps 1..n-2, rest") {
  const Timing timing = test::example_timing();
  const std::size_t n = 5;
  CHECK(walk_duration(timing, n) == Approx(0.2 + 3 * 0.8));

  Phase p = find_phase(timing, n, -0.3);
  CHECK(p.step == 0);
  CHECK(p.support == Support::Double);
  CHECK(p.t == Approx(-0.3));

  p = find_phase(timing, n, 0.1);
  CHECK((p.step == 0 && p.support == Support::Double && p.t == Approx(0.1)));

  p = find_phase(timing, n, 0.2);
  CHECK((p.step == 1 && p.support == Support::Single && p.t == Approx(0.0).margin(1e-12)));

  p = find_phase(timing, n, 0.2 + 0.6 + 0.05);
  CHECK((p.step == 1 && p.support == Support::Double && p.t == Approx(0.05)));

  p = find_phase(timing, n, 0.2 + 0.8 + 0.3);
  CHECK((p.step == 2 && p.support == Support::Single && p.t == Approx(0.3)));

  p = find_phase(timing, n, 0.2 + 2 * 0.8 + 0.7);
  CHECK((p.step == 3 && p.support == Support::Double && p.t == Approx(0.1)));

  p = find_phase(timing, n, 10.0);
  CHECK((p.step == 3 && p.support == Support::Double && p.t == Approx(10.0 - (0.2 + 2 * 0.8 + 0.6))));
}

TEST_CASE("phase start times invert find_phase") {
  const Timing timing{0.5, 0.1, 0.88};
  const std::size_t n = 9;
  for (std::size_t step = 1; step + 2 <= n; ++step) {
    for (const Support s : {Support::Single, Support::Double}) {
      const double t0 = phase_start_time(timing, step, s);
      const Phase p = find_phase(timing, n, t0 + 1e-9);
      CHECK(p.step == step);
      CHECK(p.support == s);
      CHECK(p.t == Approx(1e-9).margin(1e-12));
    }
  }
}
