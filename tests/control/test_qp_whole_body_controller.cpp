// The QP whole-body controller against independent computations: the
// recursive Newton-Euler algorithm (lib/model inverse_dynamics) at the
// acceleration the controller expects must give back its torques plus its
// contact wrenches; every wrench must lie in its foot's cone (normal force,
// friction pyramid, the CoP cop_margin inside the sole, yaw torque) and every
// torque within its fraction of the effort; the stance soles must decay at
// the stance damping; the total force must be the one asked for when the
// cones allow it, and the cones must win when they do not.

#include <catch2/catch.hpp>

#include <random>

#include <Eigen/Geometry>

#include "dcmstress/control/qp_whole_body_controller.hpp"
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
    config.kind = control::WholeBodyKind::Qp;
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
  double weight() const { return model.total_mass() * model::kGravity; }
};

/// The sole-frame wrench of a foot.
std::pair<Eigen::Vector3d, Eigen::Vector3d> in_sole(const control::FootWrench& w, const Eigen::Isometry3d& X_W_sole) {
  const Eigen::Matrix3d Rt = X_W_sole.linear().transpose();
  return {Rt * w.f_W, Rt * w.tau_W_sole};
}

/// Checks the QP's solution against RNEA and its foot cones.
void check_consistent(const Fixture& f, const control::QpWholeBodyController& wbc, const Eigen::VectorXd& tau,
                      const control::MeasuredFrames& frames, const control::WholeBodyTask& task) {
  const control::WrenchDistribution& w = wbc.wrenches();
  model::Data rnea(f.model);
  model::forward_kinematics(f.model, rnea, f.q, f.v);
  model::center_of_mass(f.model, rnea);
  model::inverse_dynamics(f.model, rnea, wbc.expected_acceleration());
  Eigen::VectorXd generalized = Eigen::VectorXd::Zero(f.model.nv());
  generalized.tail(f.model.n_joints()) = tau;
  Eigen::MatrixXd J(6, f.model.nv());
  for (int i = 0; i < 2; ++i) {
    model::frame_jacobian(f.model, rnea, *f.model.find_frame(i == 0 ? "l_sole" : "r_sole"), J);
    model::Vector6d wrench;
    wrench << w.feet[i].f_W, w.feet[i].tau_W_sole;
    generalized += J.transpose() * wrench;
  }
  CHECK((rnea.tau - generalized).cwiseAbs().maxCoeff() < 1e-6);

  const control::QpConfig& qp = f.config.qp;
  const double mu = f.config.wrench.friction / std::sqrt(2.0), tol = 1e-6;
  for (int i = 0; i < 2; ++i) {
    const auto [f_s, t_s] = in_sole(w.feet[i], frames.X_W_sole[i]);
    const double share = task.contacts.share_limit[i];
    INFO("foot " << i << ": f " << f_s.transpose() << ", tau " << t_s.transpose());
    CHECK(f_s.z() <= share * task.F_W.z() + tol);
    CHECK(f_s.z() >= (share >= 1.0 ? qp.min_normal_force : 0.0) - tol);
    CHECK(std::abs(f_s.x()) <= mu * f_s.z() + tol);
    CHECK(std::abs(f_s.y()) <= mu * f_s.z() + tol);
    CHECK(std::abs(t_s.z()) <= mu * f.config.wrench.torsion_radius * f_s.z() + tol);
    if (f_s.z() > 1.0) {
      const Eigen::Vector2d cop(-t_s.y() / f_s.z(), t_s.x() / f_s.z());
      const dcm::ConvexPolygon& polygon = f.config.foot_polygons[i];
      const double margin = wbc.statistics().saturated > 0 ? qp.saturated_cop_margin : qp.cop_margin;
      for (std::size_t j = 0; j < polygon.size(); ++j) {
        const dcm::HalfPlane e = polygon.half_plane(j);
        CHECK(e.normal.dot(cop) <= e.offset - margin + 1e-6);
      }
    }
  }
  for (int k = 0; k < f.model.n_joints(); ++k)
    CHECK(std::abs(tau[k]) <= qp.torque_fraction * f.model.joint_limits()[k].effort + 1e-6);
}

control::WholeBodyTask standing_task(const Fixture& f, const control::MeasuredFrames& frames, bool single_support) {
  control::WholeBodyTask task;
  const double F_z = f.weight() + 20.0;
  const Eigen::Vector2d cmp =
      single_support ? Eigen::Vector2d(frames.X_W_sole[0].translation().head<2>()) : Eigen::Vector2d::Zero();
  const Eigen::Vector2d F_xy = F_z * (cmp - f.data.p_W_com.head<2>()) / (-f.data.p_W_com.z());
  task.F_W = Eigen::Vector3d(F_xy.x(), F_xy.y(), F_z);
  task.heading = 0.03;
  if (single_support) {
    task.contacts.share_limit = {1.0, 0.0};
    task.contacts.swing_task = {false, true};
    task.swing.p_W = frames.X_W_sole[1].translation() + Eigen::Vector3d(0.005, -0.003, 0.005);
    task.swing.v_W = Eigen::Vector3d(0.05, 0.0, 0.02);
    task.swing.a_W = Eigen::Vector3d(0.3, 0.1, -0.2);
  }
  return task;
}

}  // namespace

TEST_CASE("QP whole-body torques: RNEA of the expected acceleration, wrenches in their cones, force met",
          "[control][qp]") {
  const bool single_support = GENERATE(false, true);
  const unsigned seed = GENERATE(1u, 2u, 3u);
  Fixture f(seed);
  control::QpWholeBodyController wbc(f.model, f.config, f.robot.q_nominal);
  control::MeasuredFrames frames;
  wbc.measure(f.data, frames);
  const control::WholeBodyTask task = standing_task(f, frames, single_support);
  const Eigen::VectorXd tau = wbc.compute(f.data, f.q, f.v, frames, task);
  INFO((single_support ? "single" : "double")
       << " support, seed " << seed << ": " << qp::to_string(wbc.solution().status));
  REQUIRE(wbc.solution().status == qp::Status::Optimal);
  CHECK(wbc.statistics().fallback == 0);
  CHECK(wbc.statistics().saturated == 0);
  check_consistent(f, wbc, tau, frames, task);
  const control::WrenchDistribution& w = wbc.wrenches();
  CHECK((w.f_W_total - task.F_W).norm() < 0.01 * f.weight());
  CHECK_FALSE(w.cmp_saturated);
  if (single_support) CHECK(w.feet[1].f_W.norm() < 1e-6);

  // The stance soles' accelerations: the stance damping's -K_d V.
  model::Data rnea(f.model);
  model::forward_kinematics(f.model, rnea, f.q, f.v);
  model::inverse_dynamics(f.model, rnea, wbc.expected_acceleration());
  for (int i = 0; i < (single_support ? 1 : 2); ++i) {
    const model::Vector6d a =
        model::frame_acceleration(f.model, rnea, *f.model.find_frame(i == 0 ? "l_sole" : "r_sole"));
    CHECK((a + f.config.qp.stance_damping * frames.V_W_sole[i]).norm() < 1e-3);
  }
}

TEST_CASE("QP whole-body controller: a force the feet cannot give is cut to what the whole sole allows",
          "[control][qp]") {
  Fixture f(4);
  control::QpWholeBodyController wbc(f.model, f.config, f.robot.q_nominal);
  control::MeasuredFrames frames;
  wbc.measure(f.data, frames);
  control::WholeBodyTask task;
  task.F_W = Eigen::Vector3d(400.0, 0.0, f.weight());  // the CMP far behind the feet
  const Eigen::VectorXd tau = wbc.compute(f.data, f.q, f.v, frames, task);
  REQUIRE(wbc.solution().status == qp::Status::Optimal);
  check_consistent(f, wbc, tau, frames, task);
  CHECK(wbc.wrenches().cmp_saturated);
  CHECK(wbc.wrenches().f_W_total.x() < 400.0 * 0.8);
  // Solved again with the saturated margin: the CoP reaches past cop_margin, to saturated_cop_margin.
  CHECK(wbc.statistics().saturated == 1);
  double heel = 0.0;  // m, the sole's back edge (x < 0)
  for (std::size_t j = 0; j < f.config.foot_polygons[0].size(); ++j)
    heel = std::min(heel, f.config.foot_polygons[0].vertex(j).x());
  for (int i = 0; i < 2; ++i) {
    const auto [f_s, t_s] = in_sole(wbc.wrenches().feet[i], frames.X_W_sole[i]);
    CHECK(-t_s.y() / f_s.z() == Approx(heel + f.config.qp.saturated_cop_margin).margin(1e-6));
  }
}

TEST_CASE("QP whole-body controller: tighter torque limits are met, or the fallback says so", "[control][qp]") {
  Fixture f(5);
  f.config.qp.torque_fraction = 0.5;
  control::QpWholeBodyController wbc(f.model, f.config, f.robot.q_nominal);
  control::MeasuredFrames frames;
  wbc.measure(f.data, frames);
  const control::WholeBodyTask task = standing_task(f, frames, false);
  const Eigen::VectorXd tau = wbc.compute(f.data, f.q, f.v, frames, task);
  REQUIRE(wbc.solution().status == qp::Status::Optimal);
  CHECK(wbc.statistics().without_torque_rows == 0);
  check_consistent(f, wbc, tau, frames, task);

  // At 1 % of every effort the stance is impossible: the torque rows go, and it says so.
  f.config.qp.torque_fraction = 0.01;
  control::QpWholeBodyController weak(f.model, f.config, f.robot.q_nominal);
  const Eigen::VectorXd tau_weak = weak.compute(f.data, f.q, f.v, frames, task);
  CHECK(weak.statistics().ticks == 1);
  CHECK(weak.statistics().without_torque_rows == 1);
  CHECK(tau_weak.allFinite());
}

TEST_CASE("QP whole-body controller: invalid settings are refused", "[control][qp]") {
  Fixture f(6);
  f.config.qp.cop_margin = 0.05;  // wider than half the 9.5 cm sole
  CHECK_THROWS_AS(control::QpWholeBodyController(f.model, f.config, f.robot.q_nominal), std::invalid_argument);
  f.config.qp.cop_margin = 0.02;
  f.config.qp.torque_fraction = 0.0;
  CHECK_THROWS_AS(control::QpWholeBodyController(f.model, f.config, f.robot.q_nominal), std::invalid_argument);
}
