#include <catch2/catch.hpp>

#include "dcmstress/dcm/footstep_sensitivity.hpp"
#include "dcmstress/dcm/reference_generator.hpp"
#include "dcmstress/test/finite_difference.hpp"
#include "example_plan.hpp"

using namespace dcmstress::dcm;

namespace {

/// Central finite difference of the planned DCM at a phase with respect to
/// footstep k, along the world axis `axis` (0: x, 1: y); returns the full
/// 3-vector derivative so that its off-axis components can be checked as well.
Eigen::Vector3d dcm_derivative(const Timing& timing, const FootstepPlan& plan, const Phase& phase, std::size_t k,
                               int axis) {
  ReferenceGenerator gen(timing, 16);
  FootstepPlan moved = plan;
  const auto dcm_with_footstep_moved = [&](double s) {
    Footstep f = plan[k];
    f.p_W[axis] += s;
    moved.replace(k, f);
    gen.update(moved);
    return gen.evaluate(phase).xi_W;
  };
  return dcmstress::test::central_difference(dcm_with_footstep_moved, 1e-5);
}

}  // namespace

TEST_CASE("both f_step formulas agree with central differences of the planned DCM") {
  for (const Timing timing : {test::example_timing(), Timing{0.5, 0.1, 0.88}}) {
    const PhaseCoefficients c(timing);
    const FootstepPlan plan = test::example_plan(10);
    const std::size_t n = plan.size();
    for (int s = 0; s <= 10; ++s) {
      // Footsteps i+1, i+2 < n-2: the end midpoint waypoint does not contain them.
      for (std::size_t i = 1; i + 5 <= n; ++i) {
        const Phase ss{i, Support::Single, timing.t_ss * s / 10.0};
        const Phase ds{i, Support::Double, timing.t_ds * s / 10.0};
        for (int axis = 0; axis < 2; ++axis) {
          const Eigen::Vector3d d_ss = dcm_derivative(timing, plan, ss, i + 1, axis);
          const Eigen::Vector3d d_ds = dcm_derivative(timing, plan, ds, i + 2, axis);
          CHECK(d_ss[axis] == Approx(f_step_single_support(c, ss.t)).margin(1e-6));
          CHECK(d_ds[axis] == Approx(f_step_double_support(c, ds.t)).margin(1e-6));
          CHECK(d_ss[1 - axis] == Approx(0.0).margin(1e-6));
          CHECK(d_ds[1 - axis] == Approx(0.0).margin(1e-6));
        }
      }
    }
  }
}

TEST_CASE("the exact sensitivity agrees with central differences everywhere, ends included") {
  const Timing timing = test::example_timing();
  const PhaseCoefficients c(timing);
  const FootstepPlan plan = test::example_plan(6);
  const std::size_t n = plan.size();
  ReferenceGenerator gen(timing, 16);
  gen.update(plan);
  for (double t = -0.4; t < gen.duration() + 0.3; t += 0.0173) {
    const Phase phase = gen.phase(t);
    for (std::size_t k = 0; k < n; ++k) {
      const double fd = dcm_derivative(timing, plan, phase, k, 0).x();
      CHECK(dcm_footstep_sensitivity(c, n, phase, k) == Approx(fd).margin(1e-6));
    }
  }
}

TEST_CASE("inside the walk the exact sensitivity is the paper's f_step") {
  const Timing timing = test::example_timing();
  const PhaseCoefficients c(timing);
  const std::size_t n = 10;
  for (std::size_t i = 1; i + 5 <= n; ++i) {
    for (int s = 0; s <= 20; ++s) {
      const Phase ss{i, Support::Single, timing.t_ss * s / 20.0};
      const Phase ds{i, Support::Double, timing.t_ds * s / 20.0};
      CHECK(dcm_footstep_sensitivity(c, n, ss, i + 1) == Approx(f_step_single_support(c, ss.t)).epsilon(1e-13));
      CHECK(dcm_footstep_sensitivity(c, n, ds, i + 2) == Approx(f_step_double_support(c, ds.t)).epsilon(1e-13));
    }
  }
}

TEST_CASE("f_step lies in (0, 1), is continuous from DS into SS and jumps from SS into DS") {
  const Timing timing = test::example_timing();
  const PhaseCoefficients c(timing);
  for (int s = 0; s <= 100; ++s) {
    const double f_ss = f_step_single_support(c, timing.t_ss * s / 100.0);
    const double f_ds = f_step_double_support(c, timing.t_ds * s / 100.0);
    CHECK((f_ss > 0.0 && f_ss < 1.0));
    CHECK((f_ds > 0.0 && f_ds < 1.0));
  }
  CHECK(f_step_double_support(c, timing.t_ds) == Approx(f_step_single_support(c, 0.0)).epsilon(1e-14));
  CHECK(f_step_single_support(c, timing.t_ss) > 2.0 * f_step_double_support(c, 0.0));
}

TEST_CASE("the adjustable footstep: p_{i+1} in SS, p_{i+2} in DS, none before the walk and in the final DS") {
  const std::size_t n = 5;
  CHECK_FALSE(adjustable_footstep(n, Phase{0, Support::Double, -0.1}).has_value());
  CHECK(adjustable_footstep(n, Phase{0, Support::Double, 0.1}) == std::optional<std::size_t>(2));
  CHECK(adjustable_footstep(n, Phase{1, Support::Single, 0.1}) == std::optional<std::size_t>(2));
  CHECK(adjustable_footstep(n, Phase{1, Support::Double, 0.1}) == std::optional<std::size_t>(3));
  CHECK(adjustable_footstep(n, Phase{3, Support::Single, 0.1}) == std::optional<std::size_t>(4));
  CHECK_FALSE(adjustable_footstep(n, Phase{3, Support::Double, 0.1}).has_value());
}
