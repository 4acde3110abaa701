// The whole-body controller's torques against an independent computation:
// the recursive Newton-Euler algorithm (lib/model inverse_dynamics) run at
// the acceleration the controller expects must give back its torques plus
// the distributed contact wrenches, and the frame accelerations of that
// solution must be the tasks: still stance soles, the swing sole on its PD
// law, the torso on its orientation PD, the joints off the legs on their
// posture PD, and the contact force the one asked for.

#include <catch2/catch.hpp>

#include <random>

#include <Eigen/Geometry>

#include "dcmstress/control/whole_body_controller.hpp"
#include "dcmstress/model/center_of_mass.hpp"
#include "dcmstress/model/dynamics.hpp"
#include "dcmstress/model/kinematics.hpp"
#include "dcmstress/model/update.hpp"
#include "dcmstress/test/toro.hpp"

using namespace dcmstress;

namespace {

struct Fixture {
  const test::RobotAssets& robot = test::toro_assets();
  const model::Model& model = robot.model;
  control::ControllerConfig config = test::toro_controller_config(0.5, 0.1);
  Eigen::VectorXd q = robot.q_nominal;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv());
  model::Data data{model};

  /// A state near the nominal stance, moving a little.
  explicit Fixture(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> small(-0.01, 0.01);
    for (int k = 0; k < model.n_joints(); ++k) {
      q[7 + k] += small(rng);
      v[6 + k] = 5.0 * small(rng);
    }
    for (int k = 0; k < 6; ++k) v[k] = 3.0 * small(rng);
    model::update(model, data, q, v);
    model::mass_matrix(model, data);
    model::nonlinear_effects(model, data);
  }

  model::FrameId frame(const std::string& name) const { return *model.find_frame(name); }
};

Eigen::Vector3d pd(double w, const Eigen::Vector3d& e, const Eigen::Vector3d& edot) {
  return w * w * e + 2.0 * w * edot;
}

}  // namespace

TEST_CASE("whole-body torques: inverse dynamics of the expected acceleration, tasks met", "[control][wbc]") {
  const bool single_support = GENERATE(false, true);
  const unsigned seed = GENERATE(1u, 2u, 3u);
  Fixture f(seed);
  control::WholeBodyController wbc(f.model, f.config, f.robot.q_nominal);
  control::MeasuredFrames frames;
  wbc.measure(f.data, frames);

  control::WholeBodyTask task;
  // The force line through the CoM (above the feet's midpoint) meets the
  // ground at the middle of the support: between the feet, or on the left sole.
  const double F_z = f.model.total_mass() * model::kGravity + 20.0;
  const Eigen::Vector2d cmp =
      single_support ? Eigen::Vector2d(frames.X_W_sole[0].translation().head<2>()) : Eigen::Vector2d::Zero();
  const Eigen::Vector2d F_xy = F_z * (cmp - f.data.p_W_com.head<2>()) / (-f.data.p_W_com.z());
  task.F_W = Eigen::Vector3d(F_xy.x(), F_xy.y(), F_z);
  task.heading = 0.03;
  const int swing = 1;  // right
  if (single_support) {
    task.contacts.share_limit = {1.0, 0.0};
    task.contacts.swing_task = {false, true};
    task.swing.p_W = frames.X_W_sole[swing].translation() + Eigen::Vector3d(0.005, -0.003, 0.005);
    task.swing.v_W = Eigen::Vector3d(0.05, 0.0, 0.02);
    task.swing.a_W = Eigen::Vector3d(0.3, 0.1, -0.2);
    task.swing.yaw = 0.02;
  }
  const Eigen::VectorXd tau = wbc.compute(f.data, f.q, f.v, frames, task);
  const Eigen::VectorXd& vdot = wbc.expected_acceleration();
  const control::WrenchDistribution& w = wbc.wrenches();
  REQUIRE_FALSE(w.cmp_saturated);
  for (int k = 0; k < f.model.n_joints(); ++k) REQUIRE(std::abs(tau[k]) < f.model.joint_limits()[k].effort);

  // RNEA at vdot: M vdot + h = [0; tau] + sum J_sole^T w_foot.
  model::Data rnea(f.model);
  model::forward_kinematics(f.model, rnea, f.q, f.v);
  model::center_of_mass(f.model, rnea);
  model::inverse_dynamics(f.model, rnea, vdot);
  Eigen::VectorXd generalized = Eigen::VectorXd::Zero(f.model.nv());
  generalized.tail(f.model.n_joints()) = tau;
  const std::array<model::FrameId, 2> soles{f.frame("l_sole"), f.frame("r_sole")};
  Eigen::MatrixXd J(6, f.model.nv());
  Eigen::Vector3d f_total = Eigen::Vector3d::Zero();
  for (int i = 0; i < 2; ++i) {
    model::frame_jacobian(f.model, rnea, soles[i], J);
    model::Vector6d wrench;
    wrench << w.feet[i].f_W, w.feet[i].tau_W_sole;
    generalized += J.transpose() * wrench;
    f_total += w.feet[i].f_W;
  }
  CHECK((rnea.tau - generalized).cwiseAbs().maxCoeff() < 1e-6);
  CHECK((f_total - task.F_W).norm() < 1e-6);

  // The tasks, read off the RNEA accelerations (J vdot + Jdot v).
  const double ws = f.config.gains.swing_frequency, wt = f.config.gains.torso_frequency;
  for (int i = 0; i < 2; ++i) {
    const model::Vector6d a = model::frame_acceleration(f.model, rnea, soles[i]);
    if (single_support && i == swing) {
      const Eigen::Vector3d a_lin = task.swing.a_W + pd(ws, task.swing.p_W - frames.X_W_sole[i].translation(),
                                                        task.swing.v_W - frames.V_W_sole[i].head<3>());
      const Eigen::Vector3d e_R =
          control::orientation_error(Eigen::AngleAxisd(task.swing.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                                     frames.X_W_sole[i].linear());
      const Eigen::Vector3d a_ang = pd(ws, e_R, -frames.V_W_sole[i].tail<3>());
      CHECK((a.head<3>() - a_lin).norm() < 1e-3);
      CHECK((a.tail<3>() - a_ang).norm() < 1e-3);
    } else {
      CHECK(a.norm() < 1e-3);
    }
  }
  const Eigen::Vector3d e_torso =
      control::orientation_error(Eigen::AngleAxisd(task.heading, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                                 frames.X_W_torso.linear());
  const Eigen::Vector3d alpha_torso = model::frame_acceleration(f.model, rnea, f.frame("torso")).tail<3>();
  // On one foot these random states ask for more moment than a 19 cm sole
  // gives (the CoP sits on the toe): the torso then yields, by design.
  if (!single_support) CHECK((alpha_torso - pd(wt, e_torso, -frames.V_W_torso.tail<3>())).norm() < 1e-3);

  const double wp = f.config.gains.posture_frequency;
  const int elbow = *f.model.find_joint("l_arm_j4");
  CHECK(vdot[6 + elbow] ==
        Approx(wp * wp * (f.robot.q_nominal[7 + elbow] - f.q[7 + elbow]) - 2.0 * wp * f.v[6 + elbow]).margin(1e-9));
}

TEST_CASE("whole-body controller: a CMP outside the support is saturated, and the torques stay consistent",
          "[control][wbc]") {
  Fixture f(4);
  control::WholeBodyController wbc(f.model, f.config, f.robot.q_nominal);
  control::MeasuredFrames frames;
  wbc.measure(f.data, frames);
  control::WholeBodyTask task;
  task.F_W = Eigen::Vector3d(400.0, 0.0, f.model.total_mass() * model::kGravity);  // CMP far behind the feet
  const Eigen::VectorXd tau = wbc.compute(f.data, f.q, f.v, frames, task);
  const control::WrenchDistribution& w = wbc.wrenches();
  CHECK(w.cmp_saturated);
  CHECK(w.f_W_total.x() < 100.0);

  model::Data rnea(f.model);
  model::forward_kinematics(f.model, rnea, f.q, f.v);
  model::center_of_mass(f.model, rnea);
  model::inverse_dynamics(f.model, rnea, wbc.expected_acceleration());
  // The base rows balance the wrenches the feet can give, not the ones asked for.
  Eigen::MatrixXd J(6, f.model.nv());
  model::Vector6d base = model::Vector6d::Zero();
  for (int i = 0; i < 2; ++i) {
    model::frame_jacobian(f.model, rnea, *f.model.find_frame(i == 0 ? "l_sole" : "r_sole"), J);
    model::Vector6d wrench;
    wrench << w.feet[i].f_W, w.feet[i].tau_W_sole;
    base += J.leftCols<6>().transpose() * wrench;
  }
  CHECK((rnea.tau.head<6>() - base).cwiseAbs().maxCoeff() < 1e-6);
  CHECK(tau.allFinite());
}
