// Closed loop on a linear inverted pendulum, before any Bullet: the planned
// reference, the stepping strategy, the DCM law (eq. (10)) and the touchdown
// policy of footstep_plan.hpp, with the commanded VRP saturated to the real
// support polygon (this saturation is the ankle strategy's limit).
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "dcmstress/dcm/reference_generator.hpp"
#include "dcmstress/dcm/step_adjuster.hpp"
#include "dcmstress/dcm/tracking.hpp"

using namespace dcmstress::dcm;

namespace {

constexpr double kMass = 76.4;             // kg, TORO
constexpr double kFootHalfLength = 0.095;  // m, TORO's 19 cm x 9.5 cm sole
constexpr double kFootHalfWidth = 0.0475;  // m
constexpr double kDt = 0.001;              // s

FootstepPlan straight_walk(std::size_t n) {
  FootstepPlan plan(n);
  for (std::size_t k = 0; k < n; ++k) {
    Footstep f;
    const bool left = k % 2 == 1;
    f.p_W << 0.15 * static_cast<double>(k < 2 ? 0 : k - 1), left ? 0.1 : -0.1, 0.0;
    f.side = left ? Side::Left : Side::Right;
    plan.push_back(f);
  }
  return plan;
}

std::vector<Eigen::Vector2d> sole(const Footstep& f) {
  std::vector<Eigen::Vector2d> corners;
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      corners.push_back(f.p_W.head<2>() +
                        yaw_rotation(f.yaw) * Eigen::Vector2d(sx * kFootHalfLength, sy * kFootHalfWidth));
    }
  }
  return corners;
}

/// The support polygon at a phase of the plan on the ground.
ConvexPolygon support(const FootstepPlan& ground, const Phase& phase) {
  const std::size_t i = phase.step;
  if (phase.support == Support::Single) {
    return ConvexPolygon::from_vertices(sole(ground[i]));
  }
  // Both feet: in the initial DS the two initial ones, later the stance foot and the landed one.
  auto corners = sole(ground[i]);
  const auto next = sole(ground[i + 1]);
  corners.insert(corners.end(), next.begin(), next.end());
  return ConvexPolygon::from_vertices(corners);
}

/// Walks 10 footsteps with the paper's simulation timing (T_SS 0.5 s, T_DS
/// 0.1 s) and pushes the CoM at t = 0.05 s of the third single support (a
/// right stance) for 0.1 s; true if the DCM comes to rest at the end.
bool recovers(double impulse, double direction, bool stepping) {
  const Timing timing{0.5, 0.1, 0.85};
  FootstepPlan plan = straight_walk(10);
  ReferenceGenerator planned(timing, plan.size());
  ReferenceGenerator adjusted(timing, plan.size());
  planned.update(plan);
  const StepAdjuster adjuster(timing, ConvexPolygon::rectangle(0.05, 0.03));
  const double b = planned.coefficients().b();
  const Eigen::Vector3d k_xi = Eigen::Vector3d::Constant(3.0);

  const double push_start = phase_start_time(timing, 4, Support::Single) + 0.05;
  const Eigen::Vector2d push_force = impulse / 0.1 * Eigen::Vector2d(std::cos(direction), std::sin(direction));

  Eigen::Vector3d x = planned.evaluate(-5.0).xi_W;
  Eigen::Vector3d xdot = (planned.evaluate(-5.0).xidot_W);
  x -= b * xdot;  // so that x + b xdot is the reference DCM
  Phase previous = planned.phase(-5.0);
  std::optional<StepAdjustment> last;
  const double t_end = planned.duration() + 2.0;
  for (double t = -5.0; t < t_end; t += kDt) {
    const Phase phase = planned.phase(t);
    if (last && last->adjusted_footstep && previous.support == Support::Single && phase.support == Support::Double) {
      land_footstep(plan, *last->adjusted_footstep, last->p_W_adjusted);
      planned.update(plan);
    }
    const DcmReference ref_plan = planned.evaluate(phase);
    const Eigen::Vector3d xi = x + b * xdot;
    DcmReference ref = ref_plan;
    if (stepping) {
      last = adjuster.solve(plan, phase, (xi - ref_plan.xi_W).head<2>());
      adjusted.update(plan, push_adjusted_waypoint(*last, timing.dz));
      ref = adjusted.evaluate(phase);
    }
    Eigen::Vector3d v_cmd = dcm_tracking_vrp(ref, xi, k_xi, b);
    v_cmd.head<2>() = support(plan, phase).closest_point(v_cmd.head<2>());
    Eigen::Vector3d xddot = desired_contact_force(x, v_cmd, kMass, b) / kMass - Eigen::Vector3d(0, 0, kGravity);
    if (t >= push_start && t < push_start + 0.1) {
      xddot.head<2>() += push_force / kMass;
    }
    x += kDt * xdot + 0.5 * kDt * kDt * xddot;
    xdot += kDt * xddot;
    previous = phase;
    if ((x + b * xdot - ref_plan.xi_W).norm() > 1.0) {
      return false;
    }
  }
  const Eigen::Vector3d rest = planned.waypoint(plan.size() - 1);
  return (x + b * xdot - rest).head<2>().norm() < 0.01;
}

/// Largest recoverable impulse in [0, 200] Ns to 0.5 Ns, by bisection.
double max_impulse(double direction, bool stepping) {
  double lo = 0.0;
  double hi = 200.0;
  while (hi - lo > 0.5) {
    const double mid = 0.5 * (lo + hi);
    (recovers(mid, direction, stepping) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

TEST_CASE("without a push the closed loop walks to rest, with and without stepping") {
  CHECK(recovers(0.0, 0.0, false));
  CHECK(recovers(0.0, 0.0, true));
}

TEST_CASE("stepping recovers larger pushes; left pushes gain more than right ones in right stance") {
  std::array<double, 4> ankle{};
  std::array<double, 4> step{};
  for (std::size_t d = 0; d < 4; ++d) {
    const double direction = 0.5 * std::numbers::pi * static_cast<double>(d);
    ankle[d] = max_impulse(direction, false);
    step[d] = max_impulse(direction, true);
    INFO("direction " << 90 * d << " deg: ankle " << ankle[d] << " Ns, ankle + stepping " << step[d] << " Ns");
    CHECK(ankle[d] > 5.0);
    CHECK(step[d] >= ankle[d]);
  }
  // Paper, Fig. 5: backward pushes gain most; the left swing foot may move
  // left freely, but only a little to the right (minimum foot distance).
  CHECK(step[2] > 1.3 * ankle[2]);
  CHECK(step[1] > 1.2 * step[3]);
}
