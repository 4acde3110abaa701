#include "body_error.hpp"

#include "principal_axes.hpp"

namespace dcmstress::sim {
namespace {

/// The inertia of a point mass m at offset d from a point, about that point.
Eigen::Matrix3d point_inertia(double m, const Eigen::Vector3d& d) {
  return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

void add_point_mass(Segment& s, double m_p, const Eigen::Vector3d& p_S) {
  const Eigen::Vector3d c = s.X_segment_com.translation();
  const Eigen::Matrix3d R = s.X_segment_com.linear();
  const Eigen::Matrix3d I_c = R * s.principal_inertia.asDiagonal() * R.transpose();
  const double mass = s.mass + m_p;
  const Eigen::Vector3d c_new = (s.mass * c + m_p * p_S) / mass;
  const Eigen::Matrix3d I_new = I_c + point_inertia(s.mass, c - c_new) + point_inertia(m_p, p_S - c_new);
  Eigen::Matrix3d R_S_com;
  Eigen::Vector3d principal;
  principal_axes(I_new, R_S_com, principal);
  s.mass = mass;
  s.X_segment_com.linear() = R_S_com;
  s.X_segment_com.translation() = c_new;
  s.principal_inertia = principal;
}

}  // namespace

RobotDescription apply_body_error(RobotDescription robot, const BodyError& error) {
  if (error.is_default()) return robot;
  robot.total_mass = 0.0;
  for (Segment& s : robot.segments) {
    s.mass *= error.mass_scale;
    s.principal_inertia *= error.mass_scale;
  }
  if (error.payload_mass > 0.0) {
    const LinkPlacement& at = robot.placement(error.payload_link);
    add_point_mass(robot.segments[at.segment], error.payload_mass, at.X_segment_link * error.p_link_payload);
  }
  for (const Segment& s : robot.segments) robot.total_mass += s.mass;
  return robot;
}

}  // namespace dcmstress::sim
