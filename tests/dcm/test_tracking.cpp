#include <catch2/catch.hpp>

#include "dcmstress/dcm/reference_generator.hpp"
#include "dcmstress/dcm/tracking.hpp"
#include "example_plan.hpp"

using namespace dcmstress::dcm;

TEST_CASE("eq. (10): no error gives the reference VRP, an error is amplified by I + b K") {
  DcmReference ref;
  ref.xi_W << 0.1, 0.2, 0.9;
  ref.v_W << 0.0, 0.25, 0.85;
  const double b = 0.3;
  ref.xidot_W = (ref.xi_W - ref.v_W) / b;
  const Eigen::Vector3d k(2.0, 3.0, 4.0);
  CHECK(dcm_tracking_vrp(ref, ref.xi_W, k, b).isApprox(ref.v_W, 1e-15));
  const Eigen::Vector3d err(0.01, -0.02, 0.005);
  const Eigen::Vector3d expected = ref.v_W + Eigen::Vector3d(1.6 * 0.01, 1.9 * -0.02, 2.2 * 0.005);
  CHECK(dcm_tracking_vrp(ref, ref.xi_W + err, k, b).isApprox(expected, 1e-15));
}

TEST_CASE("a point mass driven by the desired contact force tracks the walking DCM with rate K") {
  const Timing timing = test::example_timing();
  ReferenceGenerator gen(timing, 16);
  gen.update(test::example_plan(8));
  const double b = gen.coefficients().b();
  const double mass = 76.4;
  const Eigen::Vector3d k_xi = Eigen::Vector3d::Constant(3.0);

  const DcmReference start = gen.evaluate(0.0);
  const Eigen::Vector3d e0(0.03, -0.02, 0.01);
  Eigen::Vector3d x = start.xi_W + e0;  // at rest, so xi = x
  Eigen::Vector3d xdot = Eigen::Vector3d::Zero();
  const double dt = 1e-5;
  const double t_end = 1.5;
  for (double t = 0.0; t < t_end - dt / 2; t += dt) {
    const Eigen::Vector3d xi = x + b * xdot;
    const Eigen::Vector3d v_cmd = dcm_tracking_vrp(gen.evaluate(t), xi, k_xi, b);
    const Eigen::Vector3d F = desired_contact_force(x, v_cmd, mass, b);
    const Eigen::Vector3d xddot = F / mass - Eigen::Vector3d(0, 0, kGravity);
    x += dt * xdot + 0.5 * dt * dt * xddot;
    xdot += dt * xddot;
  }
  const Eigen::Vector3d err = x + b * xdot - gen.evaluate(t_end).xi_W;
  CHECK((err - e0 * std::exp(-3.0 * t_end)).norm() < 2e-4);
}

TEST_CASE("standing at the VRP height needs exactly the weight") {
  const Eigen::Vector3d p_W_com(0.1, 0.0, 0.85);
  const Eigen::Vector3d F = desired_contact_force(p_W_com, p_W_com, 76.4, 0.29);
  CHECK(F.isApprox(Eigen::Vector3d(0, 0, 76.4 * kGravity), 1e-15));
}
