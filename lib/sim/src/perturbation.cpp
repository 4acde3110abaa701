#include "dcmstress/sim/perturbation.hpp"

#include <utility>

namespace dcmstress::sim {

LinkForce LinkForce::from_impulse(std::string link, const Eigen::Vector3d& p_link, const Eigen::Vector3d& impulse_W,
                                  double t_start, double duration) {
  return LinkForce{std::move(link), p_link, impulse_W / duration, t_start, duration};
}

}  // namespace dcmstress::sim
