// TORO standing in a non-default world on each whole-body engine, under robots/toro's [sim]
// settings and the joint-space standing controller: on a raised ground, with a box under one
// sole, on a compliant ground whose summed normal force is the weight and under which each sole
// sinks f_z / K, and with a body error the controller does not know.

#include <catch2/catch.hpp>

#include <cstdio>
#include <vector>

#include "dcmstress/sim/simulator.hpp"
#include "dcmstress/test/toro.hpp"
#include "standing_controller.hpp"
#include "urdf_fixture.hpp"

using namespace dcmstress;
using sim::test::kWholeBodyEngines;
using sim::test::load_urdf;
using test::load_toro_model;
using test::toro_config;
using test::toro_urdf;

namespace {

sim::SimConfig toro_on(sim::EngineKind engine) {
  sim::SimConfig config = toro_config().sim;
  config.engine = engine;
  return config;
}

/// The soles' centres in the world (robot.toml's sole offsets).
std::vector<Eigen::Vector3d> soles(const sim::Simulator& simulator) {
  const test::RobotConfig& robot = toro_config();
  return {simulator.link_pose(robot.feet.left.link) * robot.feet.left.sole_offset,
          simulator.link_pose(robot.feet.right.link) * robot.feet.right.sole_offset};
}

/// Stands TORO at the nominal stance raised by dz for `seconds`; returns the feet's forces
/// averaged over the last 0.2 s.
std::vector<Eigen::Vector3d> stand(const model::Model& model, sim::Simulator& simulator, double dz, double seconds) {
  Eigen::VectorXd q0 = test::toro_nominal_stance(model);
  q0[2] += dz;
  simulator.reset(q0, Eigen::VectorXd::Zero(model.nv()));
  sim::test::StandingController controller(model, test::toro_nominal_stance(model), simulator.config().dt);
  std::vector<Eigen::Vector3d> f_W_mean(2, Eigen::Vector3d::Zero());
  int averaged = 0;
  while (simulator.time() < seconds - 1e-9) {
    const sim::RobotState s = simulator.sense();
    simulator.set_joint_torques(controller.torques(s.q, s.v));
    simulator.step();
    if (simulator.time() <= seconds - 0.2 + 1e-9) continue;
    const sim::RobotState after = simulator.sense();
    for (int f = 0; f < 2; ++f) f_W_mean[f] += after.feet[f].f_W;
    ++averaged;
  }
  for (Eigen::Vector3d& f : f_W_mean) f /= averaged;
  return f_W_mean;
}

}  // namespace

TEST_CASE("TORO stands on a ground raised by 10 cm", "[sim][toro][world]") {
  const sim::EngineKind engine = GENERATE(from_range(kWholeBodyEngines));
  CAPTURE(engine);
  const model::Model model = load_toro_model();
  sim::World world;
  world.base_height = 0.1;
  sim::Simulator simulator(*load_urdf(toro_urdf()), toro_on(engine), world);
  const std::vector<Eigen::Vector3d> f_W = stand(model, simulator, 0.1, 1.0);
  CHECK_FALSE(simulator.fall());
  const double weight = simulator.total_mass() * 9.81;
  CHECK((f_W[0] + f_W[1]).z() == Approx(weight).epsilon(0.005));
  for (const Eigen::Vector3d& p_W_sole : soles(simulator)) CHECK(p_W_sole.z() == Approx(0.1).margin(1e-3));
}

TEST_CASE("TORO with a 1 cm box under its left sole: that foot's contact is 1 cm up", "[sim][toro][world]") {
  const sim::EngineKind engine = GENERATE(from_range(kWholeBodyEngines));
  CAPTURE(engine);
  const model::Model model = load_toro_model();
  sim::Simulator flat(*load_urdf(toro_urdf()), toro_on(engine));
  flat.reset(test::toro_nominal_stance(model), Eigen::VectorXd::Zero(model.nv()));
  const Eigen::Vector3d p_W_left = soles(flat)[0];
  sim::World world;
  sim::WorldBox box;
  box.X_W_box.translation() = Eigen::Vector3d(p_W_left.x(), p_W_left.y(), 0.005);
  box.half_size = Eigen::Vector3d(0.15, 0.08, 0.005);  // under the left sole only
  world.boxes.push_back(box);
  sim::Simulator simulator(*load_urdf(toro_urdf()), toro_on(engine), world);
  stand(model, simulator, 0.01, 1.0);
  CHECK_FALSE(simulator.fall());
  const sim::RobotState s = simulator.sense();
  REQUIRE(s.feet[0].in_contact);
  REQUIRE(s.feet[1].in_contact);
  CHECK(s.feet[0].p_W_cop.z() == Approx(0.01).margin(1e-3));
  CHECK(std::abs(s.feet[1].p_W_cop.z()) < 1e-3);
  CHECK((s.feet[0].f_W + s.feet[1].f_W).z() == Approx(simulator.total_mass() * 9.81).epsilon(0.01));
}

TEST_CASE("TORO on a compliant ground: the weight is carried and each sole sinks f_z / K", "[sim][toro][world]") {
  const sim::EngineKind engine = GENERATE(from_range(kWholeBodyEngines));
  CAPTURE(engine);
  const model::Model model = load_toro_model();
  sim::World world;
  world.compliance = sim::Compliance{2e5, 2e3};  // N/m, N s/m per sole
  sim::Simulator simulator(*load_urdf(toro_urdf()), toro_on(engine), world);
  const std::vector<Eigen::Vector3d> f_W = stand(model, simulator, 0.0, 2.0);
  CHECK_FALSE(simulator.fall());
  const double weight = simulator.total_mass() * 9.81;
  CHECK((f_W[0] + f_W[1]).z() == Approx(weight).epsilon(0.005));
  const std::vector<Eigen::Vector3d> p_W_soles = soles(simulator);
  for (int f = 0; f < 2; ++f) {
    const double sink = -p_W_soles[f].z();
    const double expected = f_W[f].z() / world.compliance->stiffness;
    std::printf("%s sole %d: f_z %.2f N, sink %.4f mm, f_z / K %.4f mm\n",
                std::string(sim::engine_name(engine)).c_str(), f, f_W[f].z(), 1e3 * sink, 1e3 * expected);
    CHECK(sink == Approx(expected).epsilon(0.03));
  }
}

TEST_CASE("TORO with a payload and heavier links: the feet carry (s M + m_p) g", "[sim][toro][world]") {
  const sim::EngineKind engine = GENERATE(from_range(kWholeBodyEngines));
  CAPTURE(engine);
  const model::Model model = load_toro_model();
  sim::BodyError error;
  error.mass_scale = 1.1;
  error.payload_mass = 15.0;  // kg, on the back of the torso; the controller does not know it
  error.payload_link = toro_config().torso_link;
  error.p_link_payload = Eigen::Vector3d(-0.1, 0.0, 0.2);
  sim::Simulator simulator(*load_urdf(toro_urdf()), toro_on(engine), sim::World{}, error);
  CHECK(simulator.total_mass() == Approx(1.1 * model.total_mass() + 15.0).epsilon(1e-12));
  const std::vector<Eigen::Vector3d> f_W = stand(model, simulator, 0.0, 1.0);
  CHECK_FALSE(simulator.fall());
  CHECK((f_W[0] + f_W[1]).z() == Approx((1.1 * model.total_mass() + 15.0) * 9.81).epsilon(0.005));
}
