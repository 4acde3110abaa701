// TORO whose feet collide as meshes of its foot boxes (an STL in mm with scale 0.001 through
// package://, an OBJ by a path relative to the URDF; written by the test) stands 1 s under
// joint-space control with the same mean contact forces, centres of pressure and height as TORO
// with its box feet, on each whole-body engine.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>

#include "dcmstress/model/dynamics.hpp"
#include "dcmstress/robot/robot_assets.hpp"
#include "dcmstress/sim/simulator.hpp"
#include "dcmstress/test/mesh_files.hpp"
#include "dcmstress/test/toro.hpp"
#include "standing_controller.hpp"
#include "urdf_fixture.hpp"

using namespace dcmstress;

namespace {

constexpr int kMeanSteps = 500;  // the last 0.5 s

struct Standing {
  std::array<Eigen::Vector3d, 2> f_W_mean{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};      // N, per foot
  std::array<Eigen::Vector3d, 2> p_W_cop_mean{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // m
  int min_points = 1 << 30;  // contact points of a foot, least and most
  int max_points = 0;
  double max_f_xy = 0.0;                                 // N, the largest horizontal force on a foot
  Eigen::Vector3d p_W_pelvis = Eigen::Vector3d::Zero();  // m, at the end
};

Standing stand(const robot::RobotAssets& robot, sim::EngineKind engine, int steps) {
  sim::SimConfig config = robot.config.sim;
  config.engine = engine;
  sim::Simulator simulator(*robot.urdf, config);
  simulator.reset(robot.q_nominal, Eigen::VectorXd::Zero(robot.model.nv()));
  sim::test::StandingController controller(robot.model, robot.q_nominal, config.dt);
  Standing out;
  for (int k = 0; k < steps; ++k) {
    const sim::RobotState s = simulator.sense();
    simulator.set_joint_torques(controller.torques(s.q, s.v));
    simulator.step();
    if (k >= steps - kMeanSteps) {
      const sim::RobotState t = simulator.sense();
      for (int f = 0; f < 2; ++f) {
        out.f_W_mean[f] += t.feet[f].f_W / kMeanSteps;
        out.p_W_cop_mean[f] += t.feet[f].p_W_cop / kMeanSteps;
        out.min_points = std::min(out.min_points, t.feet[f].num_points);
        out.max_points = std::max(out.max_points, t.feet[f].num_points);
        out.max_f_xy = std::max(out.max_f_xy, t.feet[f].f_W.head<2>().norm());
      }
    }
  }
  REQUIRE_FALSE(simulator.fall());
  out.p_W_pelvis = simulator.link_pose("pelvis").translation();
  return out;
}

}  // namespace

TEST_CASE("mesh feet stand with the contact forces of the equivalent boxes", "[sim][mesh]") {
  const sim::EngineKind engine = GENERATE(from_range(sim::test::kWholeBodyEngines));
  CAPTURE(engine);
  const test::TempFolder folder("dcmstress-mesh-feet");
  test::write_mesh_foot_toro(folder.path(), test::toro_folder());
  const robot::RobotAssets meshes = robot::load_robot_assets(folder.path());
  const robot::RobotAssets& boxes = test::toro_assets();
  REQUIRE(meshes.config.sim.meshes.vertices.size() == 2);

  constexpr int kSteps = 1000;
  const Standing box = stand(boxes, engine, kSteps);
  const Standing mesh = stand(meshes, engine, kSteps);
  const double weight = boxes.model.total_mass() * model::kGravity;
  for (int f = 0; f < 2; ++f) {
    CAPTURE(f, box.f_W_mean[f].transpose(), mesh.f_W_mean[f].transpose());
    CAPTURE(box.p_W_cop_mean[f].transpose(), mesh.p_W_cop_mean[f].transpose());
    CHECK((mesh.f_W_mean[f] - box.f_W_mean[f]).norm() < 0.005 * weight);
    CHECK((mesh.p_W_cop_mean[f] - box.p_W_cop_mean[f]).norm() < 1e-3);
  }
  CHECK((mesh.f_W_mean[0] + mesh.f_W_mean[1] - Eigen::Vector3d(0.0, 0.0, weight)).norm() < 0.005 * weight);
  CAPTURE(box.p_W_pelvis.transpose(), mesh.p_W_pelvis.transpose());
  CHECK((mesh.p_W_pelvis - box.p_W_pelvis).norm() < 1e-3);
  CAPTURE(mesh.min_points, mesh.max_points, mesh.max_f_xy);
  if (engine == sim::EngineKind::kBullet) {
    // Polyhedral clipping: the sole's 4 corners at every step, as for the box.
    CHECK(mesh.min_points == 4);
    CHECK(mesh.max_f_xy < 1.0);
  } else {
    // MuJoCo 2.2's plane-mesh contact keeps at most 3 vertices (docs/mujoco.md, "Meshes"): the
    // sole rocks between corner triples; the forces agree on average, not at every step.
    CHECK(mesh.min_points >= 2);
    CHECK(mesh.max_points <= 3);
    CHECK(mesh.max_f_xy < 0.05 * weight);
  }
}
