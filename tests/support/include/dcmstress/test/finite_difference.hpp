#pragma once
/// @file
/// Test support: central differences for checking analytic derivatives, in
/// one variable and over the configuration manifold of a lib/model robot
/// (q (+) v h by model::integrate, so the base quaternion stays a rotation),
/// and the comparison of an analytic Jacobian with the central-difference one.
///
/// The functions differentiated may return a double, an Eigen vector, or a
/// pose (Eigen::Isometry3d); the difference quotient of poses is the twist
/// [linear velocity; angular velocity], both in W (6 rows).

#include <type_traits>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dcmstress/model/data.hpp"
#include "dcmstress/model/model.hpp"

namespace dcmstress::test {

/// q (+) v h (model::integrate).
Eigen::VectorXd displaced(const model::Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double h);

/// Rotation vector of R_plus R_minus' over 2h: the central difference of an
/// orientation, as an angular velocity in W.
Eigen::Vector3d angular_difference(const Eigen::Matrix3d& R_plus, const Eigen::Matrix3d& R_minus, double h);

/// The central difference quotient (plus - minus) / 2h of two values.
inline double central_quotient(double plus, double minus, double h) { return (plus - minus) / (2.0 * h); }

template <class Derived>
typename Derived::PlainObject central_quotient(const Eigen::MatrixBase<Derived>& plus,
                                               const Eigen::MatrixBase<Derived>& minus, double h) {
  return (plus - minus) / (2.0 * h);
}

/// For poses: [translation quotient; angular_difference], in W.
model::Vector6d central_quotient(const Eigen::Isometry3d& plus, const Eigen::Isometry3d& minus, double h);

namespace detail {
template <class T>
auto evaluated(T&& value) {
  if constexpr (std::is_base_of_v<Eigen::EigenBase<std::decay_t<T>>, std::decay_t<T>>) {
    return value.eval();
  } else {
    return std::decay_t<T>(std::forward<T>(value));
  }
}
}  // namespace detail

/// d/ds f(s) at s = 0, by central difference: (f(h) - f(-h)) / 2h (f(h) is
/// evaluated first).
template <class F>
auto central_difference(F&& f, double h) {
  const auto plus = detail::evaluated(f(h));
  const auto minus = detail::evaluated(f(-h));
  return central_quotient(plus, minus, h);
}

/// The derivative of f(q (+) v s) at s = 0 by central difference: f's rate
/// of change along the generalized velocity v.
template <class F>
auto directional_derivative(const model::Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v, F&& f,
                            double h) {
  return central_difference([&](double s) { return f(displaced(model, q, v, s)); }, h);
}

/// The central-difference Jacobian of f over the configuration manifold:
/// column k is the directional derivative along the unit velocity e_k
/// (model.nv() columns; 1 row for a scalar f, 6 for a pose).
template <class F>
Eigen::MatrixXd numerical_jacobian(const model::Model& model, const Eigen::VectorXd& q, F&& f, double h) {
  Eigen::MatrixXd J;
  for (int k = 0; k < model.nv(); ++k) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(model.nv(), k);
    const auto column = directional_derivative(model, q, e, f, h);
    if constexpr (std::is_arithmetic_v<std::decay_t<decltype(column)>>) {
      if (k == 0) J.resize(1, model.nv());
      J(0, k) = column;
    } else {
      if (k == 0) J.resize(column.size(), model.nv());
      J.col(k) = column;
    }
  }
  return J;
}

/// The largest entry of |A - B|; +infinity when the sizes differ.
double max_abs_difference(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& B);

/// The worst entry of the analytic Jacobian J of f at q against its
/// central-difference Jacobian: max_abs_difference(J, numerical_jacobian(model, q, f, h)).
template <class F>
double jacobian_error(const model::Model& model, const Eigen::VectorXd& q, const Eigen::Ref<const Eigen::MatrixXd>& J,
                      F&& f, double h) {
  return max_abs_difference(J, numerical_jacobian(model, q, std::forward<F>(f), h));
}

}  // namespace dcmstress::test
