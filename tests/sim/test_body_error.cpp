// The body error applied to the robot description against a direct computation (inertias about
// each segment's origin, first moments, total mass), and its effect in both engines: the block's
// centre of mass and the normal force that carries it, (s M + m_p) g.

#include <catch2/catch.hpp>

#include <limits>

#include "body_error.hpp"
#include "dcmstress/sim/simulator.hpp"
#include "robot_description.hpp"
#include "urdf_fixture.hpp"

using namespace dcmstress::sim;
using dcmstress::sim::test::kBlock;
using dcmstress::sim::test::kMiniBiped;
using dcmstress::sim::test::kWholeBodyEngines;
using dcmstress::sim::test::load_urdf;
using dcmstress::sim::test::on_engine;
using dcmstress::sim::test::standing_q;

namespace {

/// A segment's inertia about its own origin, from its principal axes at the CoM.
Eigen::Matrix3d inertia_about_origin(const Segment& s) {
  const Eigen::Matrix3d R = s.X_segment_com.linear();
  const Eigen::Vector3d c = s.X_segment_com.translation();
  return R * s.principal_inertia.asDiagonal() * R.transpose() +
         s.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
}

}  // namespace

TEST_CASE("apply_body_error: scaled masses and a payload by the parallel-axis theorem", "[sim][body_error]") {
  const RobotDescription nominal = describe_robot(*load_urdf(kMiniBiped));
  BodyError error;
  error.mass_scale = 1.2;
  error.payload_mass = 3.0;
  error.payload_link = "head";  // lumped into the pelvis segment, rotated and offset
  error.p_link_payload = Eigen::Vector3d(0.1, -0.05, 0.2);
  const RobotDescription changed = apply_body_error(nominal, error);

  CHECK(changed.total_mass == Approx(1.2 * nominal.total_mass + 3.0).epsilon(1e-14));
  const LinkPlacement& head = nominal.links.at("head");
  const Eigen::Vector3d p_S = head.X_segment_link * error.p_link_payload;
  REQUIRE(changed.segments.size() == nominal.segments.size());
  for (std::size_t i = 0; i < nominal.segments.size(); ++i) {
    CAPTURE(i);
    const Segment& before = nominal.segments[i];
    const Segment& after = changed.segments[i];
    const bool carries = static_cast<int>(i) == head.segment;
    // Directly: the scaled segment's inertia about its origin plus the point mass's, m_p (|p|^2 1 - p p^T).
    Eigen::Matrix3d I_origin = 1.2 * inertia_about_origin(before);
    Eigen::Vector3d first_moment = 1.2 * before.mass * before.X_segment_com.translation();
    if (carries) {
      I_origin += 3.0 * (p_S.squaredNorm() * Eigen::Matrix3d::Identity() - p_S * p_S.transpose());
      first_moment += 3.0 * p_S;
    }
    CHECK(after.mass == Approx(1.2 * before.mass + (carries ? 3.0 : 0.0)).epsilon(1e-14));
    CHECK((inertia_about_origin(after) - I_origin).norm() < 1e-12);
    CHECK((after.mass * after.X_segment_com.translation() - first_moment).norm() < 1e-12);
    const Eigen::Matrix3d R = after.X_segment_com.linear();
    CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    CHECK(R.determinant() == Approx(1.0));
    CHECK(after.principal_inertia.minCoeff() > 0.0);
  }
}

TEST_CASE("apply_body_error: the default error leaves the description bit for bit", "[sim][body_error]") {
  const RobotDescription nominal = describe_robot(*load_urdf(kMiniBiped));
  const RobotDescription same = apply_body_error(nominal, BodyError{});
  CHECK(same.total_mass == nominal.total_mass);
  for (std::size_t i = 0; i < nominal.segments.size(); ++i) {
    CHECK(same.segments[i].mass == nominal.segments[i].mass);
    CHECK(same.segments[i].principal_inertia == nominal.segments[i].principal_inertia);
    CHECK(same.segments[i].X_segment_com.matrix() == nominal.segments[i].X_segment_com.matrix());
  }
}

TEST_CASE("the body error is what the engines simulate: CoM and normal force (s M + m_p) g", "[sim][body_error]") {
  const EngineKind engine = GENERATE(from_range(kWholeBodyEngines));
  CAPTURE(engine);
  SimConfig config = on_engine(engine);
  config.foot_links = {"l_foot"};
  config.fall.pelvis_min_height = -std::numeric_limits<double>::infinity();
  BodyError error;
  error.mass_scale = 1.2;
  error.payload_mass = 2.0;
  error.payload_link = "l_foot";
  error.p_link_payload = Eigen::Vector3d(0.05, 0.02, 0.0);
  const Simulator nominal(*load_urdf(kBlock), config);
  Simulator sim(*load_urdf(kBlock), config, World{}, error);
  const double M = nominal.total_mass();
  CHECK(sim.total_mass() == Approx(1.2 * M + 2.0).epsilon(1e-14));
  sim.reset(standing_q(1, Eigen::Vector3d(0.0, 0.0, 0.0215)), Eigen::VectorXd::Zero(7));
  // Both bodies' centres of mass are at the block's origin; the payload pulls it towards its point.
  const Eigen::Vector3d p_W_com = Eigen::Vector3d(0.0, 0.0, 0.0215) + 2.0 / (1.2 * M + 2.0) * error.p_link_payload;
  CHECK((sim.p_W_com() - p_W_com).norm() < 1e-12);
  for (int k = 0; k < 500; ++k) sim.step();
  const RobotState s = sim.sense();
  REQUIRE(s.feet[0].in_contact);
  CHECK(s.feet[0].f_W.z() == Approx((1.2 * M + 2.0) * 9.81).epsilon(0.005));
  // The payload off the centre moves the centre of pressure under the new centre of mass.
  CHECK((s.feet[0].p_W_cop.head<2>() - sim.p_W_com().head<2>()).norm() < 1e-3);
}
