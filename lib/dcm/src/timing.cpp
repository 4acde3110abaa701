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

double PhaseCoefficients::gamma_ss(double t) const noexcept { return std::exp((t - timing_.t_ss) / b_); }

double PhaseCoefficients::gamma_ds(double t) const noexcept { return std::exp((t - timing_.t_ds) / b_); }

double PhaseCoefficients::alpha_ds(double t) const noexcept { return double_support(t).alpha; }

double PhaseCoefficients::beta_ds(double t) const noexcept { return double_support(t).beta; }

DoubleSupportCoefficients PhaseCoefficients::double_support(double t) const noexcept {
  const double tau = timing_.t_ds;
  const double g = gamma_ds(t);
  const double lag = (b_ / tau) * (1.0 - g);
  return {1.0 - t / tau - lag, t / tau - g + lag, g};
}

}  // namespace dcmstress::dcm
