// The integral action beside eq. (10) against closed forms: a constant error
// e integrates to e t without leak and to e (1 - exp(-lambda t)) / lambda
// with it; the anti-windup bound holds each axis; zero gains change nothing.

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "dcmstress/dcm/dcm_integrator.hpp"

using namespace dcmstress;

TEST_CASE("a constant DCM error integrates to e t, and the VRP offset is b K_I s", "[dcm][integral]") {
  dcm::DcmIntegralConfig config;
  config.k_i = Eigen::Vector3d(1.0, 2.0, 3.0);
  config.limit.setConstant(10.0);
  dcm::DcmIntegrator integrator(config);
  const Eigen::Vector3d e(0.01, -0.02, 0.005);
  for (int k = 0; k < 1000; ++k) integrator.update(e, 1e-3);
  CHECK((integrator.state() - e * 1.0).norm() < 1e-12);
  const double b = 0.31;
  CHECK((integrator.vrp_offset(b) - b * config.k_i.cwiseProduct(e)).norm() < 1e-12);
}

TEST_CASE("with bleed-off the state follows e (1 - exp(-lambda t)) / lambda", "[dcm][integral]") {
  dcm::DcmIntegralConfig config;
  config.k_i.setConstant(1.0);
  config.leak = 2.0;
  config.limit.setConstant(10.0);
  dcm::DcmIntegrator integrator(config);
  const Eigen::Vector3d e(0.01, 0.02, -0.03);
  const double dt = 1e-4;
  for (int k = 0; k < 10000; ++k) integrator.update(e, dt);  // t = 1 s
  const Eigen::Vector3d expected = e * (1.0 - std::exp(-config.leak * 1.0)) / config.leak;
  CHECK((integrator.state() - expected).norm() < 1e-4 * e.norm());  // explicit Euler, O(dt)
}

TEST_CASE("the anti-windup bound holds each axis", "[dcm][integral]") {
  dcm::DcmIntegralConfig config;
  config.k_i.setConstant(1.0);
  config.limit = Eigen::Vector3d(0.01, 0.02, 0.03);
  dcm::DcmIntegrator integrator(config);
  for (int k = 0; k < 100; ++k) integrator.update(Eigen::Vector3d(1.0, -1.0, 1.0), 0.01);
  CHECK(integrator.state().isApprox(Eigen::Vector3d(0.01, -0.02, 0.03)));
  // Coming back from the bound takes only the time the error needs, not the windup's.
  integrator.update(Eigen::Vector3d(-1.0, 1.0, -1.0), 0.01);
  CHECK(integrator.state().x() == Approx(0.0).margin(1e-15));
}

TEST_CASE("zero gains leave eq. (10) as it is; no time step changes nothing; bad settings are refused",
          "[dcm][integral]") {
  dcm::DcmIntegrator off{dcm::DcmIntegralConfig{}};
  off.update(Eigen::Vector3d(1.0, 1.0, 1.0), 0.1);
  CHECK(off.vrp_offset(0.31).isZero());
  dcm::DcmIntegralConfig config;
  config.k_i.setConstant(1.0);
  dcm::DcmIntegrator on(config);
  on.update(Eigen::Vector3d(1.0, 1.0, 1.0), 0.0);
  CHECK(on.state().isZero());
  config.leak = -1.0;
  CHECK_THROWS_AS(dcm::DcmIntegrator(config), std::invalid_argument);
  config.leak = 0.0;
  config.k_i.x() = std::nan("");
  CHECK_THROWS_AS(dcm::DcmIntegrator(config), std::invalid_argument);
}
