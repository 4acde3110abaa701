// The sensor model of an episode ([sensing]): a latency of k ticks returns
// the true state of k ticks before (the first state until then); observe()
// does not allocate; with sd 0 and no latency it returns the truth bit for
// bit; equal seeds and streams draw alike, another stream not; the noise has
// the asked standard deviation; a latency off the tick grid is refused.

#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Geometry>

#include "../input_error_message.hpp"
#include "dcmstress/test/allocation_counter.hpp"
#include "sensor_model.hpp"

using Catch::Matchers::Contains;
using namespace dcmstress;
using episode::Sensing;
using episode::SensorModel;

namespace {

constexpr double kDt = 0.001;
constexpr int kJoints = 4;

/// A state whose every number tells its tick i.
sim::RobotState state_at(int i) {
  sim::RobotState s;
  s.t = kDt * i;
  s.q = Eigen::VectorXd::Constant(7 + kJoints, 0.01 * i);
  s.q.segment<4>(3) << 0.0, 0.0, std::sin(0.001 * i), std::cos(0.001 * i);
  s.v = Eigen::VectorXd::Constant(6 + kJoints, -0.02 * i);
  s.feet.resize(2);
  s.feet[0].f_W.z() = 10.0 * i;
  return s;
}

}  // namespace

TEST_CASE("a latency of 3 ticks returns the state of 3 ticks before", "[sensor_model]") {
  Sensing sensing;
  sensing.latency = 3 * kDt;
  SensorModel sensors(sensing, 1, 0, kDt, state_at(-1));
  CHECK(sensors.active());
  for (int i = 0; i < 10; ++i) {
    const sim::RobotState& seen = sensors.observe(state_at(i));
    const sim::RobotState expected = state_at(i >= 3 ? i - 3 : -1);
    CHECK(seen.t == expected.t);
    CHECK(seen.q == expected.q);
    CHECK(seen.v == expected.v);
    CHECK(seen.feet[0].f_W == expected.feet[0].f_W);
  }
}

TEST_CASE("observe does not allocate", "[sensor_model]") {
  Sensing sensing;
  sensing.latency = 5 * kDt;
  sensing.joint_position_noise = 0.01;
  sensing.base_noise = 0.01;
  sensing.base_velocity_noise = 0.1;
  SensorModel sensors(sensing, 1, 0, kDt, state_at(0));
  const sim::RobotState truth = state_at(7);
  const long allocations = test::count_allocations([&] {
    for (int i = 0; i < 20; ++i) sensors.observe(truth);
  });
  CHECK(allocations == 0);
}

TEST_CASE("no latency and sd 0 return the truth bit for bit", "[sensor_model]") {
  SensorModel sensors(Sensing{}, 1, 0, kDt, state_at(0));
  CHECK_FALSE(sensors.active());
  const sim::RobotState truth = state_at(5);
  const sim::RobotState& seen = sensors.observe(truth);
  CHECK(seen.q == truth.q);
  CHECK(seen.v == truth.v);
  CHECK(seen.t == truth.t);
}

TEST_CASE("equal seeds and streams draw alike; the noise has the asked sd", "[sensor_model]") {
  Sensing sensing;
  sensing.joint_position_noise = 0.01;
  sensing.joint_velocity_noise = 0.2;
  sensing.base_velocity_noise = 0.05;
  sensing.base_noise = 0.02;
  const sim::RobotState truth = state_at(3);
  SensorModel a(sensing, 7, 2, kDt, truth);
  SensorModel b(sensing, 7, 2, kDt, truth);
  SensorModel c(sensing, 7, 3, kDt, truth);
  const int ticks = 10000;
  double sum2_q = 0.0, sum2_v = 0.0, sum2_base = 0.0, sum2_rot = 0.0;
  bool c_differs = false;
  for (int i = 0; i < ticks; ++i) {
    const sim::RobotState seen = a.observe(truth);
    CHECK(seen.q == b.observe(truth).q);
    c_differs = c_differs || seen.q != c.observe(truth).q;
    sum2_q += (seen.q.tail(kJoints) - truth.q.tail(kJoints)).squaredNorm();
    sum2_v += (seen.v.tail(kJoints) - truth.v.tail(kJoints)).squaredNorm();
    sum2_base += (seen.v.head<3>() - truth.v.head<3>()).squaredNorm();
    CHECK(seen.v.segment<3>(3) == truth.v.segment<3>(3));  // no base rate noise asked
    const Eigen::Quaterniond q_seen(seen.q[6], seen.q[3], seen.q[4], seen.q[5]);
    const Eigen::Quaterniond q_true(truth.q[6], truth.q[3], truth.q[4], truth.q[5]);
    const double angle = q_true.angularDistance(q_seen);
    sum2_rot += angle * angle;
  }
  CHECK(c_differs);
  CHECK(std::sqrt(sum2_q / (ticks * kJoints)) == Approx(0.01).epsilon(0.03));
  CHECK(std::sqrt(sum2_v / (ticks * kJoints)) == Approx(0.2).epsilon(0.03));
  CHECK(std::sqrt(sum2_base / (ticks * 3)) == Approx(0.05).epsilon(0.03));
  CHECK(std::sqrt(sum2_rot / (ticks * 3)) == Approx(0.02).epsilon(0.03));
}

TEST_CASE("a latency off the tick grid is refused", "[sensor_model]") {
  Sensing sensing;
  sensing.latency = 0.0025;
  CHECK_THAT(test::input_error_message([&] { SensorModel(sensing, 1, 0, kDt, state_at(0)); }),
             Contains("sensing.latency: 0.0025 s is not a whole number of control ticks of 0.001 s"));
  sensing.latency = 0.02;
  CHECK(episode::latency_ticks(sensing, kDt) == 20);
}
