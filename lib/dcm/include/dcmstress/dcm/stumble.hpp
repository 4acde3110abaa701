#pragma once
/// @file
/// Stumble recovery (seed paper section V): the VRP waypoint of the landing
/// foot follows the swing-foot tracking error.

#include <Eigen/Core>

namespace dcmstress::dcm {

/// Seed paper eq. (28): v_{i+1,ref}(t) = v_{i+1,push} + (t / T_SS)(r_err_x(t), r_err_y(t), 0),
/// during the single support of step i, with r_err = r - r_ref the swing-foot
/// tracking error (world frame, m) and t its local time, clamped to [0, T_SS].
Eigen::Vector3d stumble_adapted_vrp(const Eigen::Vector3d& v_W_push, const Eigen::Vector3d& r_W_err, double t,
                                    double t_ss) noexcept;

/// Seed paper eq. (27): v_{i+1,ref} = v_{i+1,push} + (p_touchdown - p_push)_xy, the
/// jump version at touchdown, which eq. (28) reaches continuously at t = T_SS.
Eigen::Vector3d touchdown_adapted_vrp(const Eigen::Vector3d& v_W_push, const Eigen::Vector3d& p_W_touchdown,
                                      const Eigen::Vector3d& p_W_push) noexcept;

}  // namespace dcmstress::dcm
