#pragma once
/// @file
/// Planar angles: wrapping, and the heading (yaw) of a rotation.

#include <cmath>
#include <numbers>

#include <Eigen/Core>

namespace dcmstress::control {

/// rad, the angle in [-pi, pi] equal to a modulo 2 pi.
inline double wrap_angle(double a) noexcept { return std::remainder(a, 2.0 * std::numbers::pi); }

/// rad, the heading of R about world z: the angle of its x axis in the xy-plane.
inline double yaw_of(const Eigen::Matrix3d& R) noexcept { return std::atan2(R(1, 0), R(0, 0)); }

}  // namespace dcmstress::control
