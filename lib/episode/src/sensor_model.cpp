#include "sensor_model.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

#include "dcmstress/input_error.hpp"
#include "stream_salt.hpp"

namespace dcmstress::episode {
namespace {

/// How far a latency may lie from a whole number of ticks, in ticks.
constexpr double kTickTolerance = 1e-9;

/// Adds sd times a standard normal draw to each of v's entries.
template <typename Segment>
void add_noise(Segment&& v, double sd, CounterRandom& random) noexcept {
  if (sd == 0.0) return;
  for (Eigen::Index k = 0; k < v.size(); ++k) v[k] += sd * random.normal();
}

}  // namespace

std::size_t latency_ticks(const Sensing& sensing, double dt) {
  const double ticks = sensing.latency / dt;
  const double whole = std::round(ticks);
  if (std::abs(ticks - whole) > kTickTolerance) {
    std::ostringstream what;
    what << "sensing.latency: " << sensing.latency << " s is not a whole number of control ticks of " << dt
         << " s (allowed: a multiple of " << dt << " s)";
    throw InputError(what.str());
  }
  return static_cast<std::size_t>(whole);
}

SensorModel::SensorModel(const Sensing& sensing, std::uint64_t seed, std::uint64_t stream, double dt,
                         const sim::RobotState& first)
    : sd_(sensing),
      active_(!sensing.is_default()),
      ring_(latency_ticks(sensing, dt) + 1, first),
      out_(first),
      streams_{purpose_stream(seed, stream, "sensing.joint_position_noise"),
               purpose_stream(seed, stream, "sensing.joint_velocity_noise"),
               purpose_stream(seed, stream, "sensing.base_noise"),
               purpose_stream(seed, stream, "sensing.base_rate_noise"),
               purpose_stream(seed, stream, "sensing.base_velocity_noise")} {}

const sim::RobotState& SensorModel::observe(const sim::RobotState& truth) {
  ring_[head_] = truth;
  head_ = (head_ + 1) % ring_.size();
  // Now the oldest slot: written ring_.size() - 1 ticks ago (this truth when there is no latency).
  out_ = ring_[head_];
  const Eigen::Index n = out_.q.size() - 7;
  add_noise(out_.q.tail(n), sd_.joint_position_noise, streams_[0]);
  add_noise(out_.v.tail(n), sd_.joint_velocity_noise, streams_[1]);
  if (sd_.base_noise != 0.0) {
    Eigen::Vector3d delta;
    add_noise(delta.setZero(), sd_.base_noise, streams_[2]);
    const Eigen::Quaterniond q_W_base(out_.q[6], out_.q[3], out_.q[4], out_.q[5]);
    const double angle = delta.norm();
    const Eigen::Quaterniond noise =
        angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, delta / angle)) : Eigen::Quaterniond::Identity();
    const Eigen::Quaterniond measured = (q_W_base * noise).normalized();
    out_.q.segment<4>(3) << measured.x(), measured.y(), measured.z(), measured.w();
  }
  add_noise(out_.v.segment<3>(3), sd_.base_rate_noise, streams_[3]);
  add_noise(out_.v.head<3>(), sd_.base_velocity_noise, streams_[4]);
  return out_;
}

}  // namespace dcmstress::episode
