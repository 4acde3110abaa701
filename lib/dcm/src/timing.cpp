#include "dcmstress/dcm/timing.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dcmstress::dcm {

namespace {

void require_positive(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("Timing::") + name + " must be finite and > 0, got " +
                                std::to_string(value));
  }
}

}  // namespace

void validate(const Timing& timing) {
  require_positive(timing.t_ss, "t_ss");
  require_positive(timing.t_ds, "t_ds");
  require_positive(timing.dz, "dz");
}

PhaseCoefficients::PhaseCoefficients(const Timing& timing) : timing_(timing) {
  validate(timing);
  b_ = std::sqrt(timing.dz / kGravity);
  a0_ = alpha_ds(0.0);
  b0_ = beta_ds(0.0);
  g0_ = gamma_ds(0.0);
  gs0_ = gamma_ss(0.0);
}

double PhaseCoefficients::gamma_ss(double t) const noexcept {
  return std::exp((t - timing_.t_ss) / b_);
}

double PhaseCoefficients::gamma_ds(double t) const noexcept {
  return std::exp((t - timing_.t_ds) / b_);
}

double PhaseCoefficients::alpha_ds(double t) const noexcept {
  const double tau = timing_.t_ds;
  return 1.0 - t / tau - (b_ / tau) * (1.0 - gamma_ds(t));
}

double PhaseCoefficients::beta_ds(double t) const noexcept {
  const double tau = timing_.t_ds;
  const double g = gamma_ds(t);
  return t / tau - g + (b_ / tau) * (1.0 - g);
}

}  // namespace dcmstress::dcm
