#include "dcmstress/dcm/stumble.hpp"

#include <algorithm>

namespace dcmstress::dcm {

Eigen::Vector3d stumble_adapted_vrp(const Eigen::Vector3d& v_W_push, const Eigen::Vector3d& r_W_err, double t,
                                    double t_ss) noexcept {
  const double weight = std::clamp(t / t_ss, 0.0, 1.0);
  return v_W_push + weight * Eigen::Vector3d(r_W_err.x(), r_W_err.y(), 0.0);
}

Eigen::Vector3d touchdown_adapted_vrp(const Eigen::Vector3d& v_W_push, const Eigen::Vector3d& p_W_touchdown,
                                      const Eigen::Vector3d& p_W_push) noexcept {
  const Eigen::Vector3d p_err = p_W_touchdown - p_W_push;
  return v_W_push + Eigen::Vector3d(p_err.x(), p_err.y(), 0.0);
}

}  // namespace dcmstress::dcm
