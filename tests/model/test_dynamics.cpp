#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include <Eigen/Cholesky>

#include "dcmstress/model/center_of_mass.hpp"
#include "dcmstress/model/dynamics.hpp"
#include "dcmstress/model/kinematics.hpp"
#include "dcmstress/test/finite_difference.hpp"
#include "dcmstress/test/random_state.hpp"
#include "dcmstress/test/toro.hpp"

using namespace dcmstress::model;
namespace test = dcmstress::test;

namespace {

double potential_at(const Model& model, Data& data, const Eigen::VectorXd& q) {
  forward_kinematics(model, data, q);
  center_of_mass(model, data);
  return potential_energy(model, data);
}

// Kinetic energy and momenta from body motions obtained by central
// differences of body poses along v, independent of the Jacobians and of M.
struct BodyMotion {
  double kinetic_energy = 0.0;
  Eigen::Vector3d linear_momentum = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_momentum_com = Eigen::Vector3d::Zero();
};

BodyMotion body_motion(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  constexpr double h = 1e-6;
  Data at(model);
  Data plus(model);
  Data minus(model);
  forward_kinematics(model, at, q);
  center_of_mass(model, at);
  forward_kinematics(model, plus, test::displaced(model, q, v, h));
  forward_kinematics(model, minus, test::displaced(model, q, v, -h));
  BodyMotion motion;
  for (std::size_t i = 0; i < model.bodies().size(); ++i) {
    const Inertia& inertia = model.bodies()[i].inertia;
    const Eigen::Vector3d c = at.X_W_body[i] * inertia.p_B_com;
    const Eigen::Vector3d c_dot =
        (plus.X_W_body[i] * inertia.p_B_com - minus.X_W_body[i] * inertia.p_B_com) / (2.0 * h);
    const Eigen::Vector3d w = test::angular_difference(plus.X_W_body[i].linear(), minus.X_W_body[i].linear(), h);
    const Eigen::Matrix3d R = at.X_W_body[i].linear();
    const Eigen::Matrix3d I_W = R * inertia.I_com_B * R.transpose();
    motion.kinetic_energy += 0.5 * inertia.mass * c_dot.squaredNorm() + 0.5 * w.dot(I_W * w);
    motion.linear_momentum += inertia.mass * c_dot;
    motion.angular_momentum_com += (c - at.p_W_com).cross(inertia.mass * c_dot) + I_W * w;
  }
  return motion;
}

}  // namespace

TEST_CASE("the gravity vector is the derivative of the potential energy") {
  const Model model = test::load_toro_model();
  Data data(model);
  Data data_fd(model);
  std::mt19937 rng(7);
  constexpr double h = 1e-6;
  double worst = 0.0;
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::VectorXd q = test::random_configuration(model, rng);
    forward_kinematics(model, data, q);
    center_of_mass(model, data);
    generalized_gravity(model, data);
    const auto potential = [&](const Eigen::VectorXd& q_fd) { return potential_at(model, data_fd, q_fd); };
    worst = std::max(worst, test::jacobian_error(model, q, data.g.transpose(), potential, h));
  }
  CHECK(worst < 1e-5);  // N or N m; the base force is m g = 749 N
}

TEST_CASE("the mass matrix is symmetric positive definite and gives the kinetic energy") {
  const Model model = test::load_toro_model();
  Data data(model);
  std::mt19937 rng(8);
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::VectorXd q = test::random_configuration(model, rng);
    const Eigen::VectorXd v = test::random_velocity(model, rng);
    forward_kinematics(model, data, q);
    mass_matrix(model, data);
    CHECK((data.M - data.M.transpose()).cwiseAbs().maxCoeff() < 1e-12);
    const Eigen::LLT<Eigen::MatrixXd> llt(data.M);
    CHECK(llt.info() == Eigen::Success);
    CHECK(data.M.topLeftCorner<3, 3>().isApprox(model.total_mass() * Eigen::Matrix3d::Identity(), 1e-12));
    const double T = 0.5 * v.dot(data.M * v);
    CHECK(T == Approx(body_motion(model, q, v).kinetic_energy).epsilon(1e-7));
  }
}

TEST_CASE("the centroidal momentum agrees with the sum over the bodies") {
  const Model model = test::load_toro_model();
  Data data(model);
  std::mt19937 rng(9);
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::VectorXd q = test::random_configuration(model, rng);
    const Eigen::VectorXd v = test::random_velocity(model, rng);
    forward_kinematics(model, data, q, v);
    center_of_mass(model, data);
    const Vector6d h_W = centroidal_momentum(model, data);
    const BodyMotion motion = body_motion(model, q, v);
    CHECK((h_W.head<3>() - motion.linear_momentum).cwiseAbs().maxCoeff() < 1e-6);
    CHECK((h_W.tail<3>() - motion.angular_momentum_com).cwiseAbs().maxCoeff() < 1e-6);
    CHECK((h_W.head<3>() - model.total_mass() * com_velocity(model, data)).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("inverse dynamics is M vdot + h, and h is g at rest") {
  const Model model = test::load_toro_model();
  Data data(model);
  std::mt19937 rng(11);
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::VectorXd q = test::random_configuration(model, rng);
    const Eigen::VectorXd v = test::random_velocity(model, rng);
    const Eigen::VectorXd vdot = test::random_velocity(model, rng);
    forward_kinematics(model, data, q, Eigen::VectorXd::Zero(model.nv()));
    center_of_mass(model, data);
    generalized_gravity(model, data);
    nonlinear_effects(model, data);
    CHECK((data.h - data.g).cwiseAbs().maxCoeff() < 1e-9);
    forward_kinematics(model, data, q, v);
    mass_matrix(model, data);
    nonlinear_effects(model, data);
    inverse_dynamics(model, data, vdot);
    CHECK((data.tau - (data.M * vdot + data.h)).cwiseAbs().maxCoeff() < 1e-9);
  }
}

TEST_CASE("the velocity terms of h do no work beyond the change of the kinetic energy") {
  // With vdot = 0 along q(t) = q (+) v t: dT/dt = v' (h - g) = v' Mdot v / 2.
  const Model model = test::load_toro_model();
  Data data(model);
  Data data_fd(model);
  std::mt19937 rng(12);
  constexpr double eps = 1e-6;
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::VectorXd q = test::random_configuration(model, rng);
    const Eigen::VectorXd v = test::random_velocity(model, rng);
    forward_kinematics(model, data, q, v);
    center_of_mass(model, data);
    generalized_gravity(model, data);
    nonlinear_effects(model, data);
    const auto kinetic_energy = [&](const Eigen::VectorXd& q_fd) {
      forward_kinematics(model, data_fd, q_fd);
      mass_matrix(model, data_fd);
      return 0.5 * v.dot(data_fd.M * v);
    };
    const double T_dot = test::directional_derivative(model, q, v, kinetic_energy, eps);
    CHECK(v.dot(data.h - data.g) == Approx(T_dot).epsilon(1e-6).margin(1e-6));
  }
}

TEST_CASE("the base rows of h are the rate of change of the linear momentum plus m g") {
  const Model model = test::load_toro_model();
  Data data(model);
  Data data_fd(model);
  Eigen::MatrixXd J_com(3, model.nv());
  std::mt19937 rng(13);
  constexpr double eps = 1e-6;
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::VectorXd q = test::random_configuration(model, rng);
    const Eigen::VectorXd v = test::random_velocity(model, rng);
    forward_kinematics(model, data, q, v);
    nonlinear_effects(model, data);
    const auto com_velocity_at = [&](const Eigen::VectorXd& q_fd) {
      forward_kinematics(model, data_fd, q_fd);
      center_of_mass(model, data_fd);
      com_jacobian(model, data_fd, J_com);
      return (J_com * v).eval();
    };
    const Eigen::Vector3d a_com = test::directional_derivative(model, q, v, com_velocity_at, eps);
    const Eigen::Vector3d expected = model.total_mass() * (a_com + Eigen::Vector3d(0.0, 0.0, kGravity));
    CHECK((data.h.head<3>() - expected).cwiseAbs().maxCoeff() < 1e-5);
  }
}

TEST_CASE("frame_acceleration is J vdot + Jdot v") {
  const Model model = test::load_toro_model();
  Data data(model);
  Data data_fd(model);
  Eigen::MatrixXd J(6, model.nv());
  std::mt19937 rng(14);
  constexpr double eps = 1e-6;
  double worst = 0.0;
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::VectorXd q = test::random_configuration(model, rng);
    const Eigen::VectorXd v = test::random_velocity(model, rng);
    const Eigen::VectorXd vdot = test::random_velocity(model, rng);
    forward_kinematics(model, data, q, v);
    inverse_dynamics(model, data, vdot);
    for (FrameId frame = 0; frame < model.frames().size(); ++frame) {
      const auto velocity_at = [&](const Eigen::VectorXd& q_fd) {
        forward_kinematics(model, data_fd, q_fd);
        frame_jacobian(model, data_fd, frame, J);
        return (J * v).eval();
      };
      forward_kinematics(model, data_fd, q);
      frame_jacobian(model, data_fd, frame, J);
      const Vector6d J_vdot = J * vdot;
      const Vector6d Jdot_v = test::directional_derivative(model, q, v, velocity_at, eps);
      const Vector6d expected = J_vdot + Jdot_v;
      worst = std::max(worst, (frame_acceleration(model, data, frame) - expected).cwiseAbs().maxCoeff());
    }
  }
  CHECK(worst < 1e-6);
}
