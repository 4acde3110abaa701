// The static world on each whole-body engine, with a one-sole block (tests/sim/data/block.urdf)
// and the sled: a raised ground, a box under the sole, friction on a slope, an obstacle box, a
// height field the same surface on both engines and where it must be.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>

#include "dcmstress/counter_random.hpp"
#include "dcmstress/sim/simulator.hpp"
#include "urdf_fixture.hpp"

using namespace dcmstress::sim;
using dcmstress::sim::test::kBlock;
using dcmstress::sim::test::kSled;
using dcmstress::sim::test::kWholeBodyEngines;
using dcmstress::sim::test::load_urdf;
using dcmstress::sim::test::on_engine;
using dcmstress::sim::test::standing_q;

namespace {

constexpr double kHalfHeight = 0.02;  // m, the block's sole box

SimConfig block_config(EngineKind engine, double friction = 0.9) {
  SimConfig config = on_engine(engine);
  config.foot_links = {"l_foot"};
  config.foot_friction = 1.0;
  config.ground_friction = friction;
  config.fall.pelvis_min_height = -std::numeric_limits<double>::infinity();
  config.fall.com_max_distance_to_support = std::numeric_limits<double>::infinity();
  return config;
}

/// The block released at rest with its centre at p_W and orientation q_W, stepped for `seconds`.
RobotState settle(Simulator& sim, const Eigen::Vector3d& p_W, double seconds,
                  const Eigen::Quaterniond& q_W = Eigen::Quaterniond::Identity()) {
  Eigen::VectorXd q = standing_q(1, p_W);
  q.segment<4>(3) = q_W.coeffs();
  sim.reset(q, Eigen::VectorXd::Zero(7));
  while (sim.time() < seconds - 1e-9) sim.step();
  return sim.sense();
}

WorldBox box(const Eigen::Vector3d& p_W_center, const Eigen::Vector3d& half_size, bool obstacle = false) {
  WorldBox b;
  b.X_W_box.translation() = p_W_center;
  b.half_size = half_size;
  b.obstacle = obstacle;
  return b;
}

/// A height field of 21 x 21 vertices, 5 cm apart, centred at the origin, heights h(x, y).
template <class F>
HeightField height_field(F&& h) {
  HeightField field;
  field.cell = 0.05;
  field.nx = 21;
  field.ny = 21;
  for (int j = 0; j < field.ny; ++j) {
    for (int i = 0; i < field.nx; ++i) field.heights.push_back(h(field.cell * (i - 10), field.cell * (j - 10)));
  }
  return field;
}

}  // namespace

TEST_CASE("a raised ground carries the block at its height with its weight", "[sim][world]") {
  const EngineKind engine = GENERATE(from_range(kWholeBodyEngines));
  CAPTURE(engine);
  World world;
  world.base_height = 0.1;
  Simulator sim(*load_urdf(kBlock), block_config(engine), world);
  const RobotState s = settle(sim, Eigen::Vector3d(0.0, 0.0, 0.1 + kHalfHeight + 0.002), 0.5);
  const double weight = sim.total_mass() * 9.81;
  CHECK(s.q[2] == Approx(0.1 + kHalfHeight).margin(5e-4));
  REQUIRE(s.feet[0].in_contact);
  CHECK(s.feet[0].f_W.z() == Approx(weight).epsilon(0.005));
  CHECK(s.feet[0].p_W_cop.z() == Approx(0.1).margin(5e-4));
  CHECK_FALSE(sim.fall());
}

TEST_CASE("a box under the sole raises its contact to the box's top", "[sim][world]") {
  const EngineKind engine = GENERATE(from_range(kWholeBodyEngines));
  CAPTURE(engine);
  World world;
  world.boxes.push_back(box(Eigen::Vector3d(0.3, 0.0, 0.015), Eigen::Vector3d(0.2, 0.2, 0.015)));  // top at 3 cm
  Simulator sim(*load_urdf(kBlock), block_config(engine), world);
  const RobotState on_box = settle(sim, Eigen::Vector3d(0.3, 0.0, 0.03 + kHalfHeight + 0.002), 0.5);
  REQUIRE(on_box.feet[0].in_contact);
  CHECK(on_box.feet[0].p_W_cop.z() == Approx(0.03).margin(5e-4));
  CHECK(on_box.feet[0].f_W.z() == Approx(sim.total_mass() * 9.81).epsilon(0.005));
  const RobotState beside = settle(sim, Eigen::Vector3d(-0.3, 0.0, kHalfHeight + 0.002), 0.5);
  REQUIRE(beside.feet[0].in_contact);
  CHECK(std::abs(beside.feet[0].p_W_cop.z()) < 5e-4);
}

TEST_CASE("on a 10 degree slope the block slides at friction 0.1 and holds at 0.9", "[sim][world]") {
  const EngineKind engine = GENERATE(from_range(kWholeBodyEngines));
  CAPTURE(engine);
  const double slope = 10.0 * std::numbers::pi / 180.0;                                     // tan = 0.176
  const Eigen::Quaterniond q_W_slope(Eigen::AngleAxisd(-slope, Eigen::Vector3d::UnitY()));  // rising along +x
  World world;
  WorldBox ramp = box(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 0.5, 0.05));
  ramp.X_W_box.linear() = q_W_slope.toRotationMatrix();
  world.boxes.push_back(ramp);
  const Eigen::Vector3d p_W_start = q_W_slope * Eigen::Vector3d(0.0, 0.0, 0.05 + kHalfHeight + 0.001);
  bool in_contact = false;
  const auto travel = [&](double friction) {
    Simulator sim(*load_urdf(kBlock), block_config(engine, friction), world);
    const RobotState s0 = settle(sim, p_W_start, 0.1, q_W_slope);
    while (sim.time() < 0.6 - 1e-9) sim.step();
    in_contact = sim.sense().feet[0].in_contact;               // MuJoCo's sliding box chatters: checked at rest only
    return (sim.sense().q.head<3>() - s0.q.head<3>()).norm();  // over 0.5 s
  };
  CHECK(travel(0.9) < 2e-4);
  CHECK(in_contact);
  // Sliding down at g (sin - mu cos) = 0.74 m/s^2 from about 0.07 m/s: 0.13 m in 0.5 s.
  CHECK(travel(0.1) > 0.05);
}

TEST_CASE("a link on an obstacle box is a contact but no fall; on a ground box it is a fall", "[sim][world]") {
  const EngineKind engine = GENERATE(from_range(kWholeBodyEngines));
  CAPTURE(engine);
  const bool obstacle = GENERATE(false, true);
  CAPTURE(obstacle);
  SimConfig config = block_config(engine);
  World world;
  world.boxes.push_back(box(Eigen::Vector3d(0.0, 0.0, 0.025), Eigen::Vector3d(0.3, 0.3, 0.025), obstacle));
  // The sled's base box (0.1 m thick) lands on the box; its small foot stays in the air.
  Simulator sled(*load_urdf(kSled), config, world);
  sled.reset(standing_q(1, Eigen::Vector3d(0.0, 0.0, 0.05 + 0.05 + 0.002)), Eigen::VectorXd::Zero(7));
  for (int k = 0; k < 200; ++k) sled.step();
  CHECK(sled.link_pose("pelvis").translation().z() == Approx(0.1).margin(1e-3));  // resting on the box's top
  CHECK(sled.fall().has_value() == !obstacle);
  if (!obstacle) CHECK(sled.fall()->reason == FallReason::kNonFootContact);
  // A sole on an obstacle is sensed as on any ground.
  Simulator block(*load_urdf(kBlock), config, world);
  const RobotState s = settle(block, Eigen::Vector3d(0.0, 0.0, 0.05 + kHalfHeight + 0.002), 0.3);
  REQUIRE(s.feet[0].in_contact);
  CHECK(s.feet[0].f_W.z() == Approx(block.total_mass() * 9.81).epsilon(0.005));
  CHECK(s.feet[0].p_W_cop.z() == Approx(0.05).margin(5e-4));
}

TEST_CASE("a tilted planar height field carries the block on its plane, x along columns", "[sim][world]") {
  const EngineKind engine = GENERATE(from_range(kWholeBodyEngines));
  CAPTURE(engine);
  const auto plane = [](double x, double y) { return 0.05 + 0.1 * x + 0.05 * y; };
  World world;
  world.height_field = height_field(plane);
  world.height_field->p_W_center = Eigen::Vector2d(0.1, -0.05);
  Simulator sim(*load_urdf(kBlock), block_config(engine), world);
  const Eigen::Vector3d n_W = Eigen::Vector3d(-0.1, -0.05, 1.0).normalized();
  const Eigen::Quaterniond q_W_plane = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n_W);
  const Eigen::Vector2d xy(0.15, 0.0);
  const double z_surface = plane(xy.x() - 0.1, xy.y() + 0.05);
  const RobotState s =
      settle(sim, Eigen::Vector3d(xy.x(), xy.y(), z_surface) + (kHalfHeight + 0.002) * n_W, 0.5, q_W_plane);
  REQUIRE(s.feet[0].in_contact);
  // The sole's centre lies on the plane.
  const Eigen::Isometry3d X_W_foot = sim.link_pose("l_foot");
  const Eigen::Vector3d p_W_sole = X_W_foot * Eigen::Vector3d(0.0, 0.0, -kHalfHeight);
  CHECK(p_W_sole.z() == Approx(plane(p_W_sole.x() - 0.1, p_W_sole.y() + 0.05)).margin(1e-3));
  CHECK((X_W_foot.linear().col(2) - n_W).norm() < 2e-3);
  CHECK(s.feet[0].f_W.dot(n_W) == Approx(sim.total_mass() * 9.81 * n_W.z()).epsilon(0.01));
}

TEST_CASE("a random height field is the same surface on both engines", "[sim][world]") {
  dcmstress::CounterRandom random(7, 0);
  World world;
  world.height_field = height_field([&](double, double) { return 0.01 * random.normal(); });
  Eigen::Vector3d p_W_rest[2];
  Eigen::Vector3d z_W_rest[2];
  for (int e = 0; e < 2; ++e) {
    const EngineKind engine = kWholeBodyEngines[e];
    CAPTURE(engine);
    Simulator sim(*load_urdf(kBlock), block_config(engine), world);
    const RobotState s = settle(sim, Eigen::Vector3d(0.02, 0.03, 0.06), 1.0);
    CHECK(s.feet[0].in_contact);
    CHECK(s.v.head<3>().norm() < 1e-3);  // at rest
    p_W_rest[e] = s.q.head<3>();
    z_W_rest[e] = sim.link_pose("l_foot").linear().col(2);
  }
  CAPTURE(p_W_rest[0].transpose(), p_W_rest[1].transpose());
  CHECK((p_W_rest[0] - p_W_rest[1]).norm() < 1e-3);
  CHECK((z_W_rest[0] - z_W_rest[1]).norm() < 1e-2);
}

TEST_CASE("a flat height field (no height range) carries the block at its height", "[sim][world]") {
  const EngineKind engine = GENERATE(from_range(kWholeBodyEngines));
  CAPTURE(engine);
  World world;
  world.height_field = height_field([](double, double) { return 0.02; });
  Simulator sim(*load_urdf(kBlock), block_config(engine), world);
  // Off the grid: Bullet's box whose corners sit on vertices chatters (docs/bullet.md, pitfall 18).
  const RobotState s = settle(sim, Eigen::Vector3d(0.013, 0.021, 0.02 + kHalfHeight + 0.002), 0.5);
  REQUIRE(s.feet[0].in_contact);
  CHECK(s.feet[0].num_points >= 4);  // Bullet's manifold keeps 4; MuJoCo has one per prism touched (29)
  CHECK(s.q[2] == Approx(0.02 + kHalfHeight).margin(5e-4));
  CHECK(s.feet[0].f_W.z() == Approx(sim.total_mass() * 9.81).epsilon(0.005));
}
