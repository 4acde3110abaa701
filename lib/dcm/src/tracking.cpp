#include "dcmstress/dcm/tracking.hpp"

#include "dcmstress/dcm/timing.hpp"

namespace dcmstress::dcm {

Eigen::Vector3d dcm_tracking_vrp(const DcmReference& ref, const Eigen::Vector3d& xi_W, const Eigen::Vector3d& k_xi,
                                 double b) noexcept {
  const Eigen::Vector3d v_W_ref = ref.xi_W - b * ref.xidot_W;
  const Eigen::Vector3d gain = Eigen::Vector3d::Ones() + b * k_xi;
  return v_W_ref + gain.cwiseProduct(xi_W - ref.xi_W);
}

Eigen::Vector3d desired_contact_force(const Eigen::Vector3d& p_W_com, const Eigen::Vector3d& v_W_cmd, double mass,
                                      double b) noexcept {
  return (mass / (b * b)) * (p_W_com - v_W_cmd) + Eigen::Vector3d(0.0, 0.0, mass * kGravity);
}

}  // namespace dcmstress::dcm
