// Today's behaviour, stored: the MJCF text of the test biped and every 20th state of a scripted
// episode with contacts and a push, per whole-body engine, under robots/toro's settings (MLCP,
// foot-foot collision). A default world must reproduce them bit for bit. After an intended
// change of behaviour, DCMSTRESS_UPDATE_GOLDEN=1 rewrites the files (and the commit says why).

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "dcmstress/sim/simulator.hpp"
#include "mujoco_model.hpp"
#include "robot_description.hpp"
#include "urdf_fixture.hpp"

using namespace dcmstress::sim;
using dcmstress::sim::test::kMiniBiped;
using dcmstress::sim::test::kWholeBodyEngines;
using dcmstress::sim::test::load_urdf;
using dcmstress::sim::test::on_engine;
using dcmstress::sim::test::standing_q;

namespace {

SimConfig toro_like(EngineKind engine) {
  SimConfig config = on_engine(engine);
  config.foot_friction = 0.9;
  config.ground_friction = 0.9;
  config.foot_foot_collision = true;
  return config;
}

/// Every 20th state of 400 steps under sinusoidal torques and a push on the pelvis, one line
/// each: t, q, v, both feet's force, CoP and point count, in the shortest round-trip form.
std::string scripted_rows(Simulator& sim) {
  const int n = sim.num_joints();
  sim.reset(standing_q(n, Eigen::Vector3d(0.0, 0.0, 0.985)), Eigen::VectorXd::Zero(6 + n));
  sim.add_link_force(
      LinkForce::from_impulse("pelvis", Eigen::Vector3d(0.05, 0.0, 0.1), Eigen::Vector3d(8.0, 3.0, 0.0), 0.1, 0.05));
  std::ostringstream out;
  out.precision(17);
  for (int k = 0; k < 400; ++k) {
    Eigen::VectorXd tau(n);
    for (int i = 0; i < n; ++i) tau[i] = 20.0 * std::sin(0.01 * k * (i + 1));
    sim.set_joint_torques(tau);
    sim.step();
    if ((k + 1) % 20 != 0) continue;
    const RobotState s = sim.sense();
    out << s.t;
    for (int i = 0; i < s.q.size(); ++i) out << ' ' << s.q[i];
    for (int i = 0; i < s.v.size(); ++i) out << ' ' << s.v[i];
    for (const FootContact& foot : s.feet) {
      for (int i = 0; i < 3; ++i) out << ' ' << foot.f_W[i];
      for (int i = 0; i < 3; ++i) out << ' ' << foot.p_W_cop[i];
      out << ' ' << foot.num_points;
    }
    out << '\n';
  }
  return out.str();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Compares `actual` with the stored file, or rewrites the file when DCMSTRESS_UPDATE_GOLDEN is set.
void check_golden(const std::string& path, const std::string& actual) {
  if (std::getenv("DCMSTRESS_UPDATE_GOLDEN") != nullptr) std::ofstream(path, std::ios::binary) << actual;
  const std::string stored = read_text(path);
  REQUIRE_FALSE(stored.empty());
  CHECK(actual == stored);
}

}  // namespace

TEST_CASE("the default world writes today's MJCF text", "[sim][world]") {
  const RobotDescription robot = describe_robot(*load_urdf(kMiniBiped));
  std::vector<int> foot_of_segment(robot.segments.size(), -1);
  foot_of_segment[robot.links.at("l_foot").segment] = 0;
  foot_of_segment[robot.links.at("r_foot").segment] = 1;
  check_golden("tests/sim/data/world_default.xml",
               mujoco_mjcf(robot, toro_like(EngineKind::kMujoco), World{}, foot_of_segment));
}

TEST_CASE("the default world gives today's trajectory bit for bit", "[sim][world]") {
  const EngineKind engine = GENERATE(from_range(kWholeBodyEngines));
  CAPTURE(engine);
  Simulator sim(*load_urdf(kMiniBiped), toro_like(engine));
  check_golden("tests/sim/data/world_default_" + std::string(engine_name(engine)) + ".txt", scripted_rows(sim));
}
