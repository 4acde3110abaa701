#include "body_meter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dcmstress::episode {
namespace {

/// max over the vertices v of a and b of u.(v - p).
double support_gap(std::span<const Eigen::Vector2d> a, std::span<const Eigen::Vector2d> b, const Eigen::Vector2d& u,
                   const Eigen::Vector2d& p) noexcept {
  double gap = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& v : a) gap = std::max(gap, u.dot(v - p));
  for (const Eigen::Vector2d& v : b) gap = std::max(gap, u.dot(v - p));
  return gap;
}

/// The unit normal of the line through x and y (to its right seen from x), or none.
std::optional<Eigen::Vector2d> normal_of(const Eigen::Vector2d& x, const Eigen::Vector2d& y) noexcept {
  const Eigen::Vector2d d = y - x;
  const double length = d.norm();
  if (!(length > 1e-12)) return std::nullopt;
  return Eigen::Vector2d(d.y(), -d.x()) / length;
}

/// m, the distance from p to the segment from x to y.
double segment_distance(const Eigen::Vector2d& x, const Eigen::Vector2d& y, const Eigen::Vector2d& p) noexcept {
  const Eigen::Vector2d d = y - x;
  const double s = d.squaredNorm() > 0.0 ? std::clamp((p - x).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (x + s * d - p).norm();
}

}  // namespace

double hull_margin(std::span<const Eigen::Vector2d> a, std::span<const Eigen::Vector2d> b,
                   const Eigen::Vector2d& p) noexcept {
  double margin = std::numeric_limits<double>::infinity();
  const auto consider = [&](const std::optional<Eigen::Vector2d>& u) {
    if (u) margin = std::min(margin, support_gap(a, b, *u, p));
  };
  for (const std::span<const Eigen::Vector2d> polygon : {a, b})
    for (std::size_t j = 0; j < polygon.size(); ++j) consider(normal_of(polygon[j], polygon[(j + 1) % polygon.size()]));
  for (const Eigen::Vector2d& x : a)
    for (const Eigen::Vector2d& y : b) {
      const std::optional<Eigen::Vector2d> u = normal_of(x, y);
      consider(u);
      if (u) consider(Eigen::Vector2d(-*u));
    }
  if (margin >= 0.0) return margin;
  // Outside: every hull edge is one of the segments, and none is nearer to p than the hull.
  double distance = std::numeric_limits<double>::infinity();
  for (const std::span<const Eigen::Vector2d> polygon : {a, b})
    for (std::size_t j = 0; j < polygon.size(); ++j)
      distance = std::min(distance, segment_distance(polygon[j], polygon[(j + 1) % polygon.size()], p));
  for (const Eigen::Vector2d& x : a)
    for (const Eigen::Vector2d& y : b) distance = std::min(distance, segment_distance(x, y, p));
  return -distance;
}

BodyMeter::BodyMeter(const robot::RobotAssets& robot)
    : effort_(static_cast<Eigen::Index>(robot.model.joint_limits().size())),
      sole_{robot.config.feet.left.polygon, robot.config.feet.right.polygon},
      sole_W_{sole_},
      min_contact_(kContactWeightFraction * robot.model.total_mass() * -robot.config.sim.gravity_W.z()),
      min_load_(kLoadedWeightFraction * robot.model.total_mass() * -robot.config.sim.gravity_W.z()) {
  for (std::size_t k = 0; k < robot.model.joint_limits().size(); ++k)
    effort_[static_cast<Eigen::Index>(k)] = robot.model.joint_limits()[k].effort;
}

void BodyMeter::tick(const control::TickLog& log, const sim::RobotState& state, const Eigen::VectorXd& tau, double dt) {
  const Eigen::Index n = effort_.size();
  const auto qdot = state.v.tail(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double applied = std::clamp(tau[k], -effort_[k], effort_[k]);
    peak_torque_fraction_ = std::max(peak_torque_fraction_, std::abs(tau[k]) / effort_[k]);
    work_ += std::abs(applied * qdot[k]) * dt;
  }
  max_tilt_ = std::max(max_tilt_, std::acos(std::clamp(log.R_W_torso(2, 2), -1.0, 1.0)));

  // The CoP of the whole ground reaction and the support polygon of the soles in contact.
  double f_z = 0.0;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  std::array<std::span<const Eigen::Vector2d>, 2> support;
  std::size_t in_support = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const sim::FootContact& foot = state.feet[i];
    if (!foot.in_contact || foot.f_W.z() < min_contact_) continue;
    f_z += foot.f_W.z();
    moment += foot.f_W.z() * foot.p_W_cop.head<2>();
    for (std::size_t j = 0; j < sole_[i].size(); ++j)
      sole_W_[i][j] =
          (log.p_W_sole[i] + log.R_W_sole[i] * Eigen::Vector3d(sole_[i][j].x(), sole_[i][j].y(), 0.0)).head<2>();
    support[in_support++] = sole_W_[i];
  }
  if (f_z < min_load_) return;
  const double margin =
      hull_margin(support[0], in_support > 1 ? support[1] : std::span<const Eigen::Vector2d>(), moment / f_z);
  min_cop_margin_ = std::min(min_cop_margin_.value_or(margin), margin);
}

void BodyMeter::finish(EpisodeResult& result) const {
  result.indicators.peak_torque_fraction = peak_torque_fraction_;
  result.indicators.joint_work = work_;
  result.indicators.max_torso_tilt = max_tilt_;
  result.indicators.min_cop_margin = min_cop_margin_;
}

}  // namespace dcmstress::episode
