#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "dcmstress/control/wrench_distribution.hpp"

using dcmstress::control::distribute_wrench;
using dcmstress::control::SupportFoot;
using dcmstress::control::WrenchDistribution;
using dcmstress::control::WrenchDistributionConfig;
using dcmstress::dcm::ConvexPolygon;

namespace {
const ConvexPolygon kFoot = ConvexPolygon::rectangle(0.095, 0.0475);
constexpr double kMass = 76.4, kG = 9.81;
const Eigen::Vector3d kCom(0.0, 0.0, 0.87);

std::array<SupportFoot, 2> feet(double left_limit, double right_limit) {
  return {SupportFoot{Eigen::Vector3d(0.0, 0.1, 0.0), 0.0, &kFoot, left_limit},
          SupportFoot{Eigen::Vector3d(0.0, -0.1, 0.0), 0.0, &kFoot, right_limit}};
}

/// Total moment about the CoM of the distributed wrench.
Eigen::Vector3d moment_about(const Eigen::Vector3d& com, const WrenchDistribution& d,
                             const std::array<SupportFoot, 2>& f) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (int i = 0; i < 2; ++i) m += (f[i].p_W_sole - com).cross(d.feet[i].f_W) + d.feet[i].tau_W_sole;
  return m;
}
}  // namespace

TEST_CASE("standing: weight split evenly, wrench reproduced exactly", "[wrench]") {
  const auto f = feet(1.0, 1.0);
  const Eigen::Vector3d F(0.0, 0.0, kMass * kG);
  const WrenchDistribution d = distribute_wrench({}, F, Eigen::Vector3d::Zero(), kCom, f);
  CHECK(d.feet[0].share == Approx(0.5));
  CHECK(d.feet[1].share == Approx(0.5));
  CHECK((d.feet[0].f_W + d.feet[1].f_W - F).norm() < 1e-9);
  CHECK(moment_about(kCom, d, f).norm() < 1e-9);
  CHECK_FALSE(d.cmp_saturated);
}

TEST_CASE("single support: a feasible wrench is reproduced with its moment", "[wrench]") {
  const auto f = feet(1.0, 0.0);
  const Eigen::Vector3d com(0.01, 0.09, 0.87);
  const Eigen::Vector3d F(20.0, -10.0, kMass * kG), M(2.0, -3.0, 1.0);
  const WrenchDistribution d = distribute_wrench({}, F, M, com, f);
  CHECK(d.feet[1].share == 0.0);
  CHECK(d.feet[1].f_W.norm() == 0.0);
  CHECK((d.feet[0].f_W - F).norm() < 1e-9);
  CHECK((moment_about(com, d, f) - M).norm() < 1e-9);
  CHECK(kFoot.translated(f[0].p_W_sole.head<2>()).contains(d.feet[0].cop_W));
}

TEST_CASE("single support: an infeasible force line is saturated at the foot edge", "[wrench]") {
  const auto f = feet(0.0, 1.0);
  const Eigen::Vector3d com(0.0, -0.1, 0.87);
  const Eigen::Vector3d F(-300.0, 0.0, kMass * kG);
  const WrenchDistribution d = distribute_wrench({}, F, Eigen::Vector3d::Zero(), com, f);
  CHECK(d.cmp_saturated);
  CHECK(d.cop_W.x() == Approx(0.095));
  // The resultant still passes through the CoM: no moment about it.
  CHECK(moment_about(com, d, f).head<2>().norm() < 1e-9);
  CHECK(d.f_W_total.x() > -300.0);
  CHECK(d.f_W_total.x() < 0.0);
}

TEST_CASE("friction cone bounds the horizontal force", "[wrench]") {
  WrenchDistributionConfig config;
  config.friction = 0.1;
  const auto f = feet(1.0, 1.0);
  const Eigen::Vector3d F(0.0, 60.0, 500.0);
  const WrenchDistribution d = distribute_wrench(config, F, Eigen::Vector3d::Zero(), kCom, f);
  CHECK(d.f_W_total.head<2>().norm() == Approx(50.0));
}

TEST_CASE("double support: shares follow the CoP and respect the share limits", "[wrench]") {
  const Eigen::Vector3d com(0.0, 0.05, 0.87);
  const Eigen::Vector3d F(0.0, 0.0, kMass * kG);
  const WrenchDistribution even = distribute_wrench({}, F, Eigen::Vector3d::Zero(), com, feet(1.0, 1.0));
  CHECK(even.feet[0].share == Approx(0.75));
  CHECK(even.cop_W.y() == Approx(0.05));
  const WrenchDistribution capped = distribute_wrench({}, F, Eigen::Vector3d::Zero(), com, feet(0.3, 1.0));
  CHECK(capped.feet[0].share == Approx(0.3));
  CHECK(capped.feet[1].share == Approx(0.7));
  CHECK((capped.feet[0].f_W + capped.feet[1].f_W - F).norm() < 1e-9);
}

TEST_CASE("no normal force, no wrench", "[wrench]") {
  const WrenchDistribution d =
      distribute_wrench({}, Eigen::Vector3d(10.0, 0.0, -5.0), Eigen::Vector3d::Zero(), kCom, feet(1.0, 1.0));
  CHECK(d.feet[0].f_W.norm() == 0.0);
  CHECK(d.feet[1].f_W.norm() == 0.0);
}

TEST_CASE("double support: the support region is the hull of both feet", "[wrench]") {
  const auto f = feet(1.0, 1.0);
  // Between the feet (in neither polygon, inside their hull): kept.
  const Eigen::Vector3d F(0.0, 0.0, kMass * kG);
  CHECK_FALSE(distribute_wrench({}, F, Eigen::Vector3d::Zero(), kCom, f).cmp_saturated);
  // Far ahead of both feet: moved onto the front edge of the hull.
  const Eigen::Vector3d com(0.0, 0.03, 0.87);
  const WrenchDistribution d =
      distribute_wrench({}, Eigen::Vector3d(-200.0, 0.0, kMass * kG), Eigen::Vector3d::Zero(), com, f);
  CHECK(d.cmp_saturated);
  CHECK(d.cop_W.x() == Approx(0.095));
  CHECK(d.cop_W.y() == Approx(0.03));
}
