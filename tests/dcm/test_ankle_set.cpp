#include <catch2/catch.hpp>

#include "dcmstress/dcm/ankle_set.hpp"
#include "example_plan.hpp"

using namespace dcmstress::dcm;

namespace {

double hausdorff_vertices(const ConvexPolygon& a, const ConvexPolygon& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, (b.closest_point(a.vertex(i)) - a.vertex(i)).norm());
  }
  for (std::size_t j = 0; j < b.size(); ++j) {
    worst = std::max(worst, (a.closest_point(b.vertex(j)) - b.vertex(j)).norm());
  }
  return worst;
}

}  // namespace

TEST_CASE("the double support ankle set at T_DS equals the next single support set at t = 0") {
  const Timing timing = test::example_timing();
  const PhaseCoefficients c(timing);
  const FootstepPlan plan = test::example_plan(8);
  const ConvexPolygon foot = ConvexPolygon::rectangle(0.05, 0.03);
  CHECK(ankle_scale_double_support(c, timing.t_ds) == Approx(ankle_scale_single_support(c, 0.0)).epsilon(1e-14));
  for (std::size_t i = 0; i + 3 <= plan.size(); ++i) {
    const ConvexPolygon ds_end = ankle_set(c, plan, Phase{i, Support::Double, timing.t_ds}, foot);
    const ConvexPolygon ss_start = ankle_set(c, plan, Phase{i + 1, Support::Single, 0.0}, foot);
    REQUIRE(ds_end.size() == 4);
    CHECK(hausdorff_vertices(ds_end, ss_start) < 1e-14);
  }
}

TEST_CASE("the ankle sets: SS a rotated scaled foot, DS a Minkowski sum, rest the whole foot") {
  const Timing timing = test::example_timing();
  const PhaseCoefficients c(timing);
  const FootstepPlan plan = test::example_plan(6);
  const ConvexPolygon foot = ConvexPolygon::rectangle(0.05, 0.03);

  const double t = 0.25;
  const ConvexPolygon ss = ankle_set(c, plan, Phase{2, Support::Single, t}, foot);
  const double s = 1.0 - c.gamma_ss(t) + c.gamma_ss(t) * c.alpha_ds0();
  CHECK(hausdorff_vertices(ss, foot.rotated(plan[2].yaw).scaled(s)) < 1e-15);

  const ConvexPolygon ds = ankle_set(c, plan, Phase{2, Support::Double, 0.1}, foot);
  const ConvexPolygon expected = minkowski_sum(foot.rotated(plan[2].yaw).scaled(c.alpha_ds(0.1)),
                                               foot.rotated(plan[3].yaw).scaled(ankle_scale_double_support(c, 0.1)));
  CHECK(ds.size() == 8);
  CHECK(hausdorff_vertices(ds, expected) < 1e-15);

  // The set jumps from SS into DS (paper, after eq. (21)).
  const ConvexPolygon ss_end = ankle_set(c, plan, Phase{2, Support::Single, timing.t_ss}, foot);
  const ConvexPolygon ds_start = ankle_set(c, plan, Phase{2, Support::Double, 0.0}, foot);
  CHECK(hausdorff_vertices(ss_end, ds_start) > 1e-3);

  const ConvexPolygon rest = ankle_set(c, plan, Phase{4, Support::Double, timing.t_ds + 1.0}, foot);
  const double mean_yaw = 0.5 * (plan[4].yaw + plan[5].yaw);
  CHECK(hausdorff_vertices(rest, foot.rotated(mean_yaw)) < 1e-14);
}

TEST_CASE("the ankle scale factors stay in (0, 1]") {
  const Timing timing{0.5, 0.1, 0.88};
  const PhaseCoefficients c(timing);
  for (int k = 0; k <= 100; ++k) {
    const double s_ss = ankle_scale_single_support(c, timing.t_ss * k / 100.0);
    const double s_ds = ankle_scale_double_support(c, timing.t_ds * k / 100.0);
    CHECK((s_ss > 0.0 && s_ss <= 1.0));
    CHECK((s_ds > 0.0 && s_ds <= 1.0));
  }
}
