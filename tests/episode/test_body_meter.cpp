// The whole-body indicators on TORO's assets with synthetic ticks: the hull
// margin against the hull built by lib/dcm, the joint work against the
// integral of a constant power, the peak torque fraction, the torso tilt,
// the CoP margin in single and double support and the ticks that do not
// count; a tick allocates nothing.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "body_meter.hpp"
#include "dcmstress/dcm/convex_polygon.hpp"
#include "dcmstress/test/allocation_counter.hpp"
#include "dcmstress/test/toro.hpp"

using namespace dcmstress;
using namespace dcmstress::episode;

namespace {

std::vector<Eigen::Vector2d> square(const Eigen::Vector2d& centre, double half, double yaw) {
  std::vector<Eigen::Vector2d> v;
  for (const auto& [x, y] : {std::pair{half, half}, {-half, half}, {-half, -half}, {half, -half}})
    v.push_back(centre + Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(x, y));
  return v;
}

/// The reference from the hull lib/dcm builds: inside, the distance to the
/// nearest edge line; outside, minus the distance to its closest point.
double reference_margin(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& p) {
  const dcm::ConvexPolygon hull = dcm::ConvexPolygon::from_vertices(points);
  if (!hull.contains(p)) return -(hull.closest_point(p) - p).norm();
  double margin = INFINITY;
  for (std::size_t j = 0; j < hull.size(); ++j) {
    const dcm::HalfPlane h = hull.half_plane(j);
    margin = std::min(margin, h.offset - h.normal.dot(p));
  }
  return margin;
}

struct Tick {
  control::TickLog log;
  sim::RobotState state;
  Eigen::VectorXd tau;
  explicit Tick(const robot::RobotAssets& robot) {
    const auto n = static_cast<Eigen::Index>(robot.model.joint_limits().size());
    state.q = Eigen::VectorXd::Zero(7 + n);
    state.v = Eigen::VectorXd::Zero(6 + n);
    state.feet.resize(2);
    tau = Eigen::VectorXd::Zero(n);
    log.p_W_sole = {Eigen::Vector3d(0.0, 0.1, 0.0), Eigen::Vector3d(0.0, -0.1, 0.0)};
  }
  void load(std::size_t foot, double f_z, const Eigen::Vector3d& p_W_cop) {
    state.feet[foot].in_contact = true;
    state.feet[foot].f_W = Eigen::Vector3d(0, 0, f_z);
    state.feet[foot].p_W_cop = p_W_cop;
  }
};

}  // namespace

TEST_CASE("the hull margin equals the margin to the hull built by lib/dcm", "[body_meter]") {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3), yaw(-std::numbers::pi, std::numbers::pi);
  for (int trial = 0; trial < 200; ++trial) {
    const auto a = square({u(random), u(random)}, 0.05 + 0.1 * std::abs(u(random)), yaw(random));
    const auto b = square({u(random), u(random)}, 0.05 + 0.1 * std::abs(u(random)), yaw(random));
    std::vector<Eigen::Vector2d> both = a;
    both.insert(both.end(), b.begin(), b.end());
    const Eigen::Vector2d p(u(random), u(random));
    INFO("trial " << trial);
    CHECK(hull_margin(a, b, p) == Approx(reference_margin(both, p)).margin(1e-12));
    CHECK(hull_margin(a, {}, p) == Approx(reference_margin(a, p)).margin(1e-12));
  }
  // A unit square: 0.5 m inside at its centre, -1 m one metre beyond an
  // edge, -sqrt(2) m diagonally beyond a corner.
  const auto unit = square({0, 0}, 0.5, 0.0);
  CHECK(hull_margin(unit, {}, {0, 0}) == Approx(0.5));
  CHECK(hull_margin(unit, {}, {1.5, 0}) == Approx(-1.0));
  CHECK(hull_margin(unit, {}, {1.5, 1.5}) == Approx(-std::sqrt(2.0)));
}

TEST_CASE("joint work, peak torque fraction and torso tilt", "[body_meter]") {
  const robot::RobotAssets& toro = test::toro_assets();
  const double effort = toro.model.joint_limits()[0].effort;
  BodyMeter meter(toro);
  Tick tick(toro);
  tick.tau[0] = 0.5 * effort;
  tick.tau[1] = -2.0 * effort;  // clamped to the limit by the simulator
  tick.state.v[6] = -2.0;       // rad/s
  tick.state.v[7] = 1.0;
  const double tilt = 0.2;
  tick.log.R_W_torso =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY());
  for (int k = 0; k < 1000; ++k) meter.tick(tick.log, tick.state, tick.tau, 0.001);
  EpisodeResult result;
  meter.finish(result);
  const double effort_1 = toro.model.joint_limits()[1].effort;
  CHECK(*result.indicators.joint_work == Approx(0.5 * effort * 2.0 + effort_1 * 1.0));  // 1 s of |tau qdot|
  CHECK(*result.indicators.peak_torque_fraction == Approx(2.0 * effort / effort_1));
  CHECK(*result.indicators.max_torso_tilt == Approx(tilt));
  CHECK_FALSE(result.indicators.min_cop_margin);  // never loaded
}

TEST_CASE("the CoP margin of the whole ground reaction to the support polygon", "[body_meter]") {
  const robot::RobotAssets& toro = test::toro_assets();
  const double weight = toro.model.total_mass() * 9.81;
  const auto& polygon = toro.config.feet.left.polygon;  // TORO's soles: 0.19 m x 0.095 m
  const double half_length = polygon[0].x(), half_width = polygon[0].y();
  {  // single support on the left foot, CoP 2 cm behind its toe
    BodyMeter meter(toro);
    Tick tick(toro);
    tick.load(0, weight, tick.log.p_W_sole[0] + Eigen::Vector3d(half_length - 0.02, 0, 0));
    tick.load(1, 0.005 * weight, tick.log.p_W_sole[1]);  // below 1 % of the weight: not in the support
    meter.tick(tick.log, tick.state, tick.tau, 0.001);
    EpisodeResult result;
    meter.finish(result);
    CHECK(*result.indicators.min_cop_margin == Approx(0.02));
  }
  {  // double support, both feet equally loaded at their centres: the CoP between them
    BodyMeter meter(toro);
    Tick tick(toro);
    tick.load(0, 0.5 * weight, tick.log.p_W_sole[0]);
    tick.load(1, 0.5 * weight, tick.log.p_W_sole[1]);
    meter.tick(tick.log, tick.state, tick.tau, 0.001);
    EpisodeResult result;
    meter.finish(result);
    CHECK(*result.indicators.min_cop_margin == Approx(half_length));  // to the toe and heel lines of the hull
  }
  {  // a yawed foot: the polygon turns with the sole
    BodyMeter meter(toro);
    Tick tick(toro);
    tick.log.R_W_sole[0] = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    tick.load(0, weight, tick.log.p_W_sole[0] + Eigen::Vector3d(half_width - 0.01, 0, 0));
    meter.tick(tick.log, tick.state, tick.tau, 0.001);
    EpisodeResult result;
    meter.finish(result);
    CHECK(*result.indicators.min_cop_margin == Approx(0.01));
  }
  {  // a light touch (feet bearing less than 10 % of the weight) does not count
    BodyMeter meter(toro);
    Tick tick(toro);
    tick.load(0, 0.05 * weight, tick.log.p_W_sole[0] + Eigen::Vector3d(half_length + 0.1, 0, 0));
    meter.tick(tick.log, tick.state, tick.tau, 0.001);
    EpisodeResult result;
    meter.finish(result);
    CHECK_FALSE(result.indicators.min_cop_margin);
  }
}

TEST_CASE("a body meter tick allocates nothing", "[body_meter]") {
  const robot::RobotAssets& toro = test::toro_assets();
  BodyMeter meter(toro);
  Tick tick(toro);
  tick.load(0, 400.0, tick.log.p_W_sole[0]);
  tick.load(1, 400.0, tick.log.p_W_sole[1]);
  const long allocations = test::count_allocations([&] {
    for (int k = 0; k < 100; ++k) meter.tick(tick.log, tick.state, tick.tau, 0.001);
  });
  CHECK(allocations == 0);
}
