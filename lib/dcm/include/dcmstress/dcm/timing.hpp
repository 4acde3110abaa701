#pragma once
/// @file
/// Gait timing and the phase coefficients of the DCM reference (seed paper
/// section II-A, restated in docs/equations.md).

namespace dcmstress::dcm {

/// Gravitational acceleration used for the DCM time constant, m/s^2.
inline constexpr double kGravity = 9.81;

/// Timing and height of the walk; every step has the same durations.
struct Timing {
  double t_ss = 0.6;  ///< s, single support duration, > 0
  double t_ds = 0.2;  ///< s, double support duration, > 0
  double dz = 0.85;   ///< m, average CoM height above the ground, > 0
};

/// Throws std::invalid_argument naming the field if a value is not finite and > 0.
void validate(const Timing& timing);

/// The three convex coefficients of the double support DCM at one local time.
struct DoubleSupportCoefficients {
  double alpha = 0.0;  ///< weight of v_i
  double beta = 0.0;   ///< weight of v_{i+1}
  double gamma = 0.0;  ///< weight of xi_SS0[i+1]
};

/// The coefficients of the closed-form DCM, computed once per Timing.
/// All functions take the local time t of the phase they belong to.
class PhaseCoefficients {
 public:
  /// @throws std::invalid_argument if the timing is not valid (see validate()).
  explicit PhaseCoefficients(const Timing& timing);

  const Timing& timing() const noexcept { return timing_; }
  /// DCM time constant b = sqrt(dz / g), s.
  double b() const noexcept { return b_; }

  /// Seed paper eq. (4): gamma_SS(t) = exp((t - T_SS) / b).
  double gamma_ss(double t) const noexcept;
  /// Seed paper eq. (7): gamma_DS(t) = exp((t - T_DS) / b).
  double gamma_ds(double t) const noexcept;
  /// Seed paper eq. (7): alpha_DS(t) = 1 - t/T_DS - (b/T_DS)(1 - gamma_DS(t)).
  double alpha_ds(double t) const noexcept;
  /// Seed paper eq. (7): beta_DS(t) = t/T_DS - gamma_DS(t) + (b/T_DS)(1 - gamma_DS(t)).
  double beta_ds(double t) const noexcept;

  /// alpha_DS(t), beta_DS(t), gamma_DS(t) with a single exponential (hot path).
  DoubleSupportCoefficients double_support(double t) const noexcept;

  double alpha_ds0() const noexcept { return a0_; }   ///< alpha_DS(0)
  double beta_ds0() const noexcept { return b0_; }    ///< beta_DS(0)
  double gamma_ds0() const noexcept { return g0_; }   ///< gamma_DS(0)
  double gamma_ss0() const noexcept { return gs0_; }  ///< gamma_SS(0)

 private:
  Timing timing_;
  double b_;
  double a0_;
  double b0_;
  double g0_;
  double gs0_;
};

}  // namespace dcmstress::dcm
