#include <catch2/catch.hpp>

#include "dcmstress/input_error.hpp"
#include "dcmstress/model/center_of_mass.hpp"
#include "dcmstress/model/configuration.hpp"
#include "dcmstress/model/kinematics.hpp"
#include "dcmstress/model/stance.hpp"
#include "dcmstress/test/toro.hpp"

using namespace dcmstress::model;
namespace test = dcmstress::test;

namespace {

StanceSpec toro_stance(const Model& model, double knee_bend, double step_width) {
  return StanceSpec{*model.find_frame("l_sole"),
                    *model.find_frame("r_sole"),
                    *model.find_joint("l_knee"),
                    *model.find_joint("r_knee"),
                    knee_bend,
                    step_width,
                    {}};
}

}  // namespace

TEST_CASE("the nominal stance puts both soles flat on z = 0 where the stance says") {
  const Model model = test::load_toro_model();
  const auto [knee_bend, step_width] = GENERATE(table<double, double>({{1.30, 0.226}, {0.6, 0.20}, {1.0, 0.26}}));
  CAPTURE(knee_bend, step_width);
  const StanceSpec spec = toro_stance(model, knee_bend, step_width);
  const Eigen::VectorXd q = nominal_stance(model, spec);
  Data data(model);
  forward_kinematics(model, data, q);
  center_of_mass(model, data);
  const Eigen::Isometry3d X_W_lsole = frame_pose(model, data, spec.left_sole);
  const Eigen::Isometry3d X_W_rsole = frame_pose(model, data, spec.right_sole);
  CHECK(X_W_lsole.translation().isApprox(Eigen::Vector3d(0.0, 0.5 * step_width, 0.0), 1e-9));
  CHECK(X_W_rsole.translation().isApprox(Eigen::Vector3d(0.0, -0.5 * step_width, 0.0), 1e-9));
  CHECK(X_W_lsole.linear().isIdentity(1e-9));
  CHECK(X_W_rsole.linear().isIdentity(1e-9));
  CHECK(q[7 + spec.left_knee] == Approx(knee_bend));
  CHECK(q[7 + spec.right_knee] == Approx(knee_bend));
  CHECK(std::abs(data.p_W_com.x()) < 1e-9);
  CHECK(base_pose(q).linear().isIdentity(1e-12));
  for (int k = 0; k < model.n_joints(); ++k) {
    CAPTURE(model.joint_names()[k], q[7 + k]);
    CHECK(q[7 + k] >= model.joint_limits()[k].lower);
    CHECK(q[7 + k] <= model.joint_limits()[k].upper);
  }
  const int waist = *model.find_joint("waist_yaw");
  CHECK(q[7 + waist] == 0.0);
}

TEST_CASE("TORO's nominal stance of robot.toml puts the CoM at the DCM height") {
  const Model model = test::load_toro_model();
  const Eigen::VectorXd q = nominal_stance(model, test::toro_stance_spec(model));
  Data data(model);
  forward_kinematics(model, data, q);
  center_of_mass(model, data);
  CHECK(data.p_W_com.z() == Approx(test::toro_config().stance.com_height).margin(0.005));
}

TEST_CASE("TORO's nominal stance with the knees at 1.30 rad puts the CoM at 0.87 m") {
  const Model model = test::load_toro_model();
  const Eigen::VectorXd q = nominal_stance(model, toro_stance(model, 1.30, 0.226));
  Data data(model);
  forward_kinematics(model, data, q);
  center_of_mass(model, data);
  CHECK(data.p_W_com.z() == Approx(0.87).margin(0.005));
}

TEST_CASE("the posture sets joints off the legs") {
  const Model model = test::load_toro_model();
  StanceSpec spec = toro_stance(model, 1.30, 0.226);
  const int elbow = *model.find_joint("l_arm_j4");
  spec.posture = {{elbow, 0.3}};
  const Eigen::VectorXd q = nominal_stance(model, spec);
  CHECK(q[7 + elbow] == 0.3);
  Data data(model);
  forward_kinematics(model, data, q);
  center_of_mass(model, data);
  CHECK(std::abs(data.p_W_com.x()) < 1e-9);
  CHECK(frame_pose(model, data, spec.left_sole).translation().norm() == Approx(0.113));
}

TEST_CASE("a posture joint on a leg is an InputError") {
  const Model model = test::load_toro_model();
  StanceSpec spec = toro_stance(model, 1.30, 0.226);
  spec.posture = {{*model.find_joint("r_hip_pitch"), 0.3}};
  CHECK_THROWS_WITH(nominal_stance(model, spec), Catch::Matchers::Contains("posture joint 'r_hip_pitch' is on a leg"));
}

TEST_CASE("an unreachable stance is an InputError") {
  const Model model = test::load_toro_model();
  CHECK_THROWS_AS(nominal_stance(model, toro_stance(model, 0.3, 3.0)), dcmstress::InputError);
}
