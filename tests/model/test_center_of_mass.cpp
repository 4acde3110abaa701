#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "dcmstress/model/center_of_mass.hpp"
#include "dcmstress/model/configuration.hpp"
#include "dcmstress/model/kinematics.hpp"
#include "dcmstress/test/finite_difference.hpp"
#include "dcmstress/test/random_state.hpp"
#include "dcmstress/test/toro.hpp"

using namespace dcmstress::model;
namespace test = dcmstress::test;

namespace {

Eigen::Vector3d com_at(const Model& model, Data& data, const Eigen::VectorXd& q) {
  forward_kinematics(model, data, q);
  center_of_mass(model, data);
  return data.p_W_com;
}

}  // namespace

TEST_CASE("the CoM of the straight robot is 1.006 m above its soles") {
  const Model model = test::load_toro_model();
  Data data(model);
  const Eigen::Vector3d p_W_com = com_at(model, data, neutral_configuration(model));
  const double sole_z = frame_pose(model, data, *model.find_frame("l_sole")).translation().z();
  CHECK(p_W_com.z() - sole_z == Approx(1.006).margin(0.001));
  CHECK(std::abs(p_W_com.y()) < 1e-12);
}

TEST_CASE("the CoM Jacobian agrees with central differences of the CoM") {
  const Model model = test::load_toro_model();
  Data data(model);
  Data data_fd(model);
  Eigen::MatrixXd J_com(3, model.nv());
  std::mt19937 rng(5);
  constexpr double h = 1e-6;
  double worst = 0.0;
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::VectorXd q = test::random_configuration(model, rng);
    com_at(model, data, q);
    com_jacobian(model, data, J_com);
    const auto com = [&](const Eigen::VectorXd& q_fd) { return com_at(model, data_fd, q_fd); };
    worst = std::max(worst, test::jacobian_error(model, q, J_com, com, h));
  }
  CHECK(worst < 1e-6);
}

TEST_CASE("com_velocity is J_W_com v") {
  const Model model = test::load_toro_model();
  Data data(model);
  Eigen::MatrixXd J_com(3, model.nv());
  std::mt19937 rng(6);
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::VectorXd q = test::random_configuration(model, rng);
    const Eigen::VectorXd v = test::random_velocity(model, rng);
    forward_kinematics(model, data, q, v);
    center_of_mass(model, data);
    com_jacobian(model, data, J_com);
    CHECK((com_velocity(model, data) - J_com * v).cwiseAbs().maxCoeff() < 1e-12);
  }
}
