#pragma once
/// @file
/// DCM tracking (seed paper section II-B) and the contact force it implies.

#include <Eigen/Core>

#include "dcmstress/dcm/reference_generator.hpp"

namespace dcmstress::dcm {

/// Seed paper eq. (10): v_cmd = v_ref + (I + b K_xi)(xi - xi_ref), with
/// v_ref = xi_ref - b xidot_ref; k_xi is the diagonal of K_xi, 1/s, b in s.
Eigen::Vector3d dcm_tracking_vrp(const DcmReference& ref, const Eigen::Vector3d& xi_W, const Eigen::Vector3d& k_xi,
                                 double b) noexcept;

/// Force the contacts must apply to the CoM so that its VRP is v_W_cmd:
/// F = (m / b^2)(x - v_cmd) + (0, 0, m g), N (from v = x - b^2 xddot).
Eigen::Vector3d desired_contact_force(const Eigen::Vector3d& p_W_com, const Eigen::Vector3d& v_W_cmd, double mass,
                                      double b) noexcept;

}  // namespace dcmstress::dcm
