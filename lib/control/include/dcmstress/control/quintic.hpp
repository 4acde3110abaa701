#pragma once
/// @file
/// A quintic polynomial segment: the unique fifth-order polynomial that meets
/// given position, velocity and acceleration at both ends of an interval.

#include <Eigen/Core>

namespace dcmstress::control {

/// Position, velocity and acceleration of one trajectory sample.
template <int Dim>
struct Sample {
  Eigen::Matrix<double, Dim, 1> p = Eigen::Matrix<double, Dim, 1>::Zero();
  Eigen::Matrix<double, Dim, 1> v = Eigen::Matrix<double, Dim, 1>::Zero();
  Eigen::Matrix<double, Dim, 1> a = Eigen::Matrix<double, Dim, 1>::Zero();
};

/// x(tau) = sum_k c_k tau^k for tau in [0, duration], per coordinate.
template <int Dim>
class Quintic {
 public:
  using Vec = Eigen::Matrix<double, Dim, 1>;

  Quintic() = default;

  /// The segment from `from` at tau = 0 to `to` at tau = duration (> 0).
  Quintic(const Sample<Dim>& from, const Sample<Dim>& to, double duration) : duration_(duration) {
    const double T = duration, T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
    const Vec dp = to.p - from.p - from.v * T - 0.5 * from.a * T2;
    const Vec dv = to.v - from.v - from.a * T;
    const Vec da = to.a - from.a;
    c_[0] = from.p;
    c_[1] = from.v;
    c_[2] = 0.5 * from.a;
    c_[3] = (10.0 * dp - 4.0 * dv * T + 0.5 * da * T2) / T3;
    c_[4] = (-15.0 * dp + 7.0 * dv * T - da * T2) / T4;
    c_[5] = (6.0 * dp - 3.0 * dv * T + 0.5 * da * T2) / T5;
  }

  double duration() const { return duration_; }

  /// The sample at tau, clamped to [0, duration].
  Sample<Dim> operator()(double tau) const {
    const double t = tau < 0.0 ? 0.0 : (tau > duration_ ? duration_ : tau);
    Sample<Dim> s;
    s.p = c_[5];
    s.v = 5.0 * c_[5];
    s.a = 20.0 * c_[5];
    for (int k = 4; k >= 0; --k) s.p = s.p * t + c_[k];
    for (int k = 4; k >= 1; --k) s.v = s.v * t + double(k) * c_[k];
    for (int k = 4; k >= 2; --k) s.a = s.a * t + double(k * (k - 1)) * c_[k];
    return s;
  }

 private:
  Vec c_[6] = {Vec::Zero(), Vec::Zero(), Vec::Zero(), Vec::Zero(), Vec::Zero(), Vec::Zero()};
  double duration_ = 1.0;
};

}  // namespace dcmstress::control
