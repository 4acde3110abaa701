#pragma once
/// @file
/// Integral action on the DCM error, beside the seed paper's eq. (10), to
/// reject what a proportional law leaves (a mass the model lacks, a payload,
/// a CoM the model misplaces); docs/equations.md, "Integral DCM tracking":
///   s' = (xi - xi_ref) - lambda s,   each |s_k| <= s_max   (bleed-off, anti-windup)
///   v_cmd = v_ref + (I + b K_xi)(xi - xi_ref) + b K_I s.
/// With K_I = 0 it is eq. (10) itself.

#include <Eigen/Core>

namespace dcmstress::dcm {

struct DcmIntegralConfig {
  Eigen::Vector3d k_i = Eigen::Vector3d::Zero();  ///< 1/s^2, K_I's diagonal
  double leak = 0.0;                              ///< 1/s, lambda: the state decays at this rate
  Eigen::Vector3d limit{0.05, 0.05, 0.05};        ///< m s, s_max of each axis
};

class DcmIntegrator {
 public:
  /// @throws std::invalid_argument if a gain, the leak or a limit is negative or not finite.
  explicit DcmIntegrator(const DcmIntegralConfig& config);

  /// Integrates the DCM error xi - xi_ref (m) over dt (s, >= 0): explicit
  /// Euler, then the clamp. Allocation-free.
  void update(const Eigen::Vector3d& error_W, double dt) noexcept;

  /// m, the VRP offset b K_I s to add to eq. (10)'s v_cmd.
  Eigen::Vector3d vrp_offset(double b) const noexcept { return b * config_.k_i.cwiseProduct(s_); }
  const Eigen::Vector3d& state() const noexcept { return s_; }  ///< m s

 private:
  DcmIntegralConfig config_;
  Eigen::Vector3d s_ = Eigen::Vector3d::Zero();
};

}  // namespace dcmstress::dcm
