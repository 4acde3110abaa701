#include <algorithm>
#include <random>

#include <Eigen/Cholesky>
#include <catch2/catch.hpp>

#include "dcmstress/model/center_of_mass.hpp"
#include "dcmstress/model/dynamics.hpp"
#include "dcmstress/model/kinematics.hpp"
#include "toro_fixture.hpp"

using namespace dcmstress::model;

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
    const Eigen::Vector3d c_dot = (plus.X_W_body[i] * inertia.p_B_com - minus.X_W_body[i] * inertia.p_B_com) / (2.0 * h);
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
  const Model model = test::load_toro();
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
    for (int k = 0; k < model.nv(); ++k) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(model.nv(), k);
      const double dU = (potential_at(model, data_fd, test::displaced(model, q, e, h)) -
                         potential_at(model, data_fd, test::displaced(model, q, e, -h))) / (2.0 * h);
      worst = std::max(worst, std::abs(data.g[k] - dU));
    }
  }
  CHECK(worst < 1e-5);  // N or N m; the base force is m g = 749 N
}

TEST_CASE("the mass matrix is symmetric positive definite and gives the kinetic energy") {
  const Model model = test::load_toro();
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
  const Model model = test::load_toro();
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
