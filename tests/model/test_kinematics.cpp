#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "dcmstress/model/configuration.hpp"
#include "dcmstress/model/kinematics.hpp"
#include "dcmstress/test/finite_difference.hpp"
#include "dcmstress/test/random_state.hpp"
#include "dcmstress/test/toro.hpp"

using namespace dcmstress::model;
namespace test = dcmstress::test;

TEST_CASE("with all joints at zero TORO stands straight with its soles 1.1455 m below the pelvis") {
  const Model model = test::load_toro_model();
  Data data(model);
  forward_kinematics(model, data, neutral_configuration(model));
  const Eigen::Isometry3d X_W_lsole = frame_pose(model, data, *model.find_frame("l_sole"));
  const Eigen::Isometry3d X_W_rsole = frame_pose(model, data, *model.find_frame("r_sole"));
  CHECK(X_W_lsole.translation().isApprox(Eigen::Vector3d(0.04, 0.113, -1.1455), 1e-12));
  CHECK(X_W_rsole.translation().isApprox(Eigen::Vector3d(0.04, -0.113, -1.1455), 1e-12));
  CHECK(X_W_lsole.linear().isIdentity(1e-12));
  const Eigen::Isometry3d X_W_head = frame_pose(model, data, *model.find_frame("head"));
  CHECK(X_W_head.translation().isApprox(Eigen::Vector3d(0.055, 0.0, 0.401), 1e-12));
}

TEST_CASE("every frame Jacobian agrees with central differences of forward kinematics") {
  const Model model = test::load_toro_model();
  Data data(model);
  Data data_fd(model);
  Eigen::MatrixXd J(6, model.nv());
  std::mt19937 rng(3);
  constexpr double h = 1e-6;
  double worst = 0.0;
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::VectorXd q = test::random_configuration(model, rng);
    forward_kinematics(model, data, q);
    for (FrameId frame = 0; frame < model.frames().size(); ++frame) {
      frame_jacobian(model, data, frame, J);
      const auto pose = [&](const Eigen::VectorXd& q_fd) {
        forward_kinematics(model, data_fd, q_fd);
        return frame_pose(model, data_fd, frame);
      };
      worst = std::max(worst, test::jacobian_error(model, q, J, pose, h));
    }
  }
  CHECK(worst < 1e-6);
}

TEST_CASE("frame_velocity is J_W_frame v") {
  const Model model = test::load_toro_model();
  Data data(model);
  Eigen::MatrixXd J(6, model.nv());
  std::mt19937 rng(4);
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::VectorXd q = test::random_configuration(model, rng);
    const Eigen::VectorXd v = test::random_velocity(model, rng);
    forward_kinematics(model, data, q, v);
    for (FrameId frame = 0; frame < model.frames().size(); ++frame) {
      frame_jacobian(model, data, frame, J);
      CHECK((frame_velocity(model, data, frame) - J * v).cwiseAbs().maxCoeff() < 1e-12);
    }
  }
}
