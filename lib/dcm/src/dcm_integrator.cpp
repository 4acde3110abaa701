#include "dcmstress/dcm/dcm_integrator.hpp"

#include <stdexcept>

namespace dcmstress::dcm {

DcmIntegrator::DcmIntegrator(const DcmIntegralConfig& config) : config_(config) {
  if (!config.k_i.allFinite() || (config.k_i.array() < 0.0).any() || !(config.leak >= 0.0) ||
      !config.limit.allFinite() || (config.limit.array() < 0.0).any())
    throw std::invalid_argument("DcmIntegrator: k_i, leak and limit must be finite and >= 0");
}

void DcmIntegrator::update(const Eigen::Vector3d& error_W, double dt) noexcept {
  if (!(dt > 0.0)) return;
  s_ += dt * (error_W - config_.leak * s_);
  s_ = s_.cwiseMax(-config_.limit).cwiseMin(config_.limit);
}

}  // namespace dcmstress::dcm
