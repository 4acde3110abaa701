#include "dcmstress/control/qp_whole_body_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dcmstress/dcm/tracking.hpp"

namespace dcmstress::control {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kConeRowsBesidesEdges = 7;      // normal force, 4 friction, 2 yaw torque
constexpr double kTorsoInertia = 10.0;        // kg m^2, converts the torso's angular acceleration into a moment
constexpr double kCopLever = 0.1;             // m, converts a sole moment into a force: m g x this
constexpr double kAccelerationScale = 100.0;  // rad/s^2, of the leg posture residual
constexpr double kRegularization = 1e-8;      // on every unknown, scaled: keeps H positive definite

int cone_rows(const dcm::ConvexPolygon& polygon) { return kConeRowsBesidesEdges + static_cast<int>(polygon.size()); }

int inequality_rows(const ControllerConfig& config, const model::Model& model) {
  return cone_rows(config.foot_polygons[0]) + cone_rows(config.foot_polygons[1]) + model.n_joints();
}

}  // namespace

QpWholeBodyController::QpWholeBodyController(const model::Model& model, const ControllerConfig& config,
                                             const Eigen::VectorXd& q_posture)
    : model_(model),
      config_(config.qp),
      weight_(model.total_mass() * dcm::kGravity),
      friction_(config.wrench.friction / std::sqrt(2.0)),  // the pyramid inscribed in the cone
      torsion_radius_(config.wrench.torsion_radius),
      tasks_(model, config, q_posture, config.qp.stance_damping),
      fallback_(model, config, q_posture),
      polygons_(config.foot_polygons),
      effort_(model.n_joints()),
      problem_(kVariables, 6, inequality_rows(config, model)),
      solver_(kVariables, 6, inequality_rows(config, model)),
      A_(Eigen::MatrixXd::Zero(std::max(model.n_joints(), 12), kVariables)),
      b_(Eigen::VectorXd::Zero(std::max(model.n_joints(), 12))),
      C_tau_(Eigen::MatrixXd::Zero(model.n_joints(), kVariables)),
      tau0_(Eigen::VectorXd::Zero(model.n_joints())),
      vdot_(Eigen::VectorXd::Zero(model.nv())),
      tau_(Eigen::VectorXd::Zero(model.n_joints())) {
  const QpConfig& c = config.qp;
  if (!(c.torque_fraction > 0.0) || !(c.saturated_cop_margin >= 0.0) || !(c.cop_margin >= c.saturated_cop_margin) ||
      !(c.saturation_force >= 0.0) || !(c.min_normal_force >= 0.0) || !(c.stance_damping >= 0.0))
    throw std::invalid_argument(
        "QP controller: torque_fraction must be > 0; cop_margin >= saturated_cop_margin >= 0; saturation_force, "
        "min_normal_force and stance_damping >= 0");
  for (int foot = 0; foot < 2; ++foot) {
    const dcm::ConvexPolygon& polygon = polygons_[foot];
    if (polygon.size() < 3) throw std::invalid_argument("QP controller: a foot polygon needs 3 vertices or more");
    for (std::size_t j = 0; j < polygon.size(); ++j)
      if (polygon.half_plane(j).offset - config.qp.cop_margin <= 0.0)
        throw std::invalid_argument("QP controller: the sole polygon shrunk by cop_margin is empty at its origin");
  }
  cone_first_ = {0, cone_rows(polygons_[0])};
  for (int i = 0; i < 2; ++i) cop_first_[i] = cone_first_[i] + 5;  // after the normal force and friction rows
  torque_first_ = cone_rows(polygons_[0]) + cone_rows(polygons_[1]);
  for (int k = 0; k < model.n_joints(); ++k) effort_[k] = model.joint_limits()[k].effort;
}

void QpWholeBodyController::add_cost(int rows, double weight) noexcept {
  const auto A = A_.topRows(rows);
  problem_.H.noalias() += weight * A.transpose() * A;
  problem_.g.noalias() -= weight * A.transpose() * b_.head(rows);
}

// The CoP p = (-tau_y, tau_x) / f_z of each foot (sole frame) inside each
// edge n^T p <= d - margin: n_x (-tau_y) + n_y tau_x - (d - margin) f_z <= 0.
void QpWholeBodyController::set_cop_rows(const MeasuredFrames& frames, double margin) noexcept {
  for (int i = 0; i < 2; ++i) {
    const Eigen::Matrix3d& R = frames.X_W_sole[i].linear();
    const int col = 6 + 6 * i;
    for (std::size_t j = 0; j < polygons_[i].size(); ++j) {
      const int r = cop_first_[i] + static_cast<int>(j);
      const dcm::HalfPlane e = polygons_[i].half_plane(j);
      problem_.C.block<1, 3>(r, col) = (-(e.offset - margin) * R.col(2)).transpose();
      problem_.C.block<1, 3>(r, col + 3) = (R * Eigen::Vector3d(e.normal.y(), -e.normal.x(), 0.0)).transpose();
      problem_.lower[r] = -kInf;
      problem_.upper[r] = 0.0;
    }
  }
}

bool QpWholeBodyController::force_met(const Eigen::VectorXd& x, const WholeBodyTask& task) const noexcept {
  const Eigen::Vector3d f = x.segment<3>(6) + x.segment<3>(12);
  return (f - task.F_W).norm() <= config_.saturation_force * weight_;
}

void QpWholeBodyController::build(const model::Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                  const MeasuredFrames& frames, const WholeBodyTask& task) {
  const int n = model_.n_joints();
  tasks_.update(data, q, v, frames, task);
  const Eigen::VectorXd& u = tasks_.u();
  const Eigen::MatrixXd& B = tasks_.B();
  qp::Problem& P = problem_;

  // Floating-base rows: M_b (u + B a_b) + h_b = sum J_sole,b^T w.
  P.A_eq.leftCols<6>().noalias() = data.M.topRows<6>() * B;
  for (int i = 0; i < 2; ++i) P.A_eq.middleCols<6>(6 + 6 * i) = -tasks_.J_W_sole(i).leftCols<6>().transpose();
  P.b_eq.noalias() = -data.M.topRows<6>() * u;
  P.b_eq -= data.h.head<6>();

  // Torques tau = tau0 + C_tau x, within the fraction of their efforts.
  C_tau_.leftCols<6>().noalias() = data.M.bottomRows(n) * B;
  for (int i = 0; i < 2; ++i) C_tau_.middleCols<6>(6 + 6 * i) = -tasks_.J_W_sole(i).rightCols(n).transpose();
  tau0_.noalias() = data.M.bottomRows(n) * u;
  tau0_ += data.h.tail(n);
  P.C.middleRows(torque_first_, n) = C_tau_;
  P.lower.segment(torque_first_, n) = -config_.torque_fraction * effort_ - tau0_;
  P.upper.segment(torque_first_, n) = config_.torque_fraction * effort_ - tau0_;

  // Contact wrench cones, in each sole frame: a row (a_f, a_t) on [f_sole; tau_sole] is (R a_f, R a_t) on w_W.
  const double F_z = std::max(task.F_W.z(), 0.0);
  for (int i = 0; i < 2; ++i) {
    const Eigen::Matrix3d& R = frames.X_W_sole[i].linear();
    const int col = 6 + 6 * i;
    int r = cone_first_[i];
    const auto row = [&](const Eigen::Vector3d& a_f, const Eigen::Vector3d& a_t, double lo, double hi) {
      P.C.block<1, 3>(r, col) = (R * a_f).transpose();
      P.C.block<1, 3>(r, col + 3) = (R * a_t).transpose();
      P.lower[r] = lo;
      P.upper[r] = hi;
      ++r;
    };
    const double share = task.contacts.share_limit[i];
    const double hi = share * F_z;
    const double lo = share >= 1.0 ? std::min(config_.min_normal_force, hi) : 0.0;
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), none = Eigen::Vector3d::Zero();
    row(z, none, lo, hi);
    row(Eigen::Vector3d(1, 0, -friction_), none, -kInf, 0.0);
    row(Eigen::Vector3d(1, 0, friction_), none, 0.0, kInf);
    row(Eigen::Vector3d(0, 1, -friction_), none, -kInf, 0.0);
    row(Eigen::Vector3d(0, 1, friction_), none, 0.0, kInf);
    r += static_cast<int>(polygons_[i].size());  // the CoP rows: set_cop_rows
    const double yaw = friction_ * torsion_radius_;
    row(-yaw * z, z, -kInf, 0.0);
    row(yaw * z, z, 0.0, kInf);
  }

  set_cop_rows(frames, config_.cop_margin);

  // Cost.
  P.H.setZero();
  P.g.setZero();
  // The total contact force of the DCM law.
  A_.topRows(3).setZero();
  A_.block<3, 3>(0, 6).setIdentity();
  A_.block<3, 3>(0, 12).setIdentity();
  A_.topRows(3) /= weight_;
  b_.head<3>() = task.F_W / weight_;
  add_cost(3, 1.0);
  // The torso orientation PD, through the base's acceleration.
  const double s_torso = kTorsoInertia / weight_;
  A_.topRows(3).setZero();
  A_.topLeftCorner<3, 6>().noalias() = s_torso * tasks_.J_W_torso().bottomRows<3>() * B;
  b_.head<3>() = s_torso * (tasks_.torso_desired(frames, task) - tasks_.torso_drift(data));
  add_cost(3, config_.w_torso);
  // The torques, relative to their efforts.
  A_.topRows(n) = effort_.cwiseInverse().asDiagonal() * C_tau_;
  b_.head(n) = -tau0_.cwiseQuotient(effort_);
  add_cost(n, config_.w_torque);
  // Each foot's moment about its sole centre (x, y): the CoP near the centre.
  A_.topRows(4).setZero();
  for (int i = 0; i < 2; ++i) {
    A_(2 * i, 9 + 6 * i) = 1.0 / (weight_ * kCopLever);
    A_(2 * i + 1, 10 + 6 * i) = 1.0 / (weight_ * kCopLever);
  }
  b_.head<4>().setZero();
  add_cost(4, config_.w_cop);
  // The leg joints toward the posture PD (away from singular, straight legs).
  const double wp = tasks_.gains().posture_frequency;
  A_.topRows(12).setZero();
  for (int i = 0; i < 2; ++i) {
    const int first = tasks_.leg_first(i);
    A_.block<6, 6>(6 * i, 0) = B.middleRows<6>(6 + first) / kAccelerationScale;
    b_.segment<6>(6 * i) = (wp * wp * (tasks_.q_posture().segment<6>(7 + first) - q.segment<6>(7 + first)) -
                            2.0 * wp * v.segment<6>(6 + first) - u.segment<6>(6 + first)) /
                           kAccelerationScale;
  }
  add_cost(12, config_.w_leg_posture);
  P.H.diagonal().head<6>().array() += kRegularization;
  P.H.diagonal().tail<12>().array() += kRegularization / (weight_ * weight_);
}

const Eigen::VectorXd& QpWholeBodyController::compute(const model::Data& data, const Eigen::VectorXd& q,
                                                      const Eigen::VectorXd& v, const MeasuredFrames& frames,
                                                      const WholeBodyTask& task) {
  const int n = model_.n_joints();
  ++stats_.ticks;
  build(data, q, v, frames, task);
  const qp::Solution* s = &solver_.solve(problem_);
  stats_.max_iterations = std::max(stats_.max_iterations, s->iterations);
  if (s->status == qp::Status::Optimal && !force_met(s->x, task) && config_.saturated_cop_margin < config_.cop_margin) {
    // The ankle strategy at its limit: the CoP may go nearer the sole's edge.
    ++stats_.saturated;
    set_cop_rows(frames, config_.saturated_cop_margin);
    s = &solver_.solve(problem_);
    stats_.max_iterations = std::max(stats_.max_iterations, s->iterations);
  }
  if (s->status != qp::Status::Optimal) {
    // The torque limits may contradict the contact constraints: drop them.
    ++stats_.without_torque_rows;
    problem_.lower.segment(torque_first_, n).setConstant(-kInf);
    problem_.upper.segment(torque_first_, n).setConstant(kInf);
    s = &solver_.solve(problem_);
  }
  if (s->status != qp::Status::Optimal) {
    ++stats_.fallback;
    tau_ = fallback_.compute(data, q, v, frames, task);
    wrenches_ = fallback_.wrenches();
    vdot_ = fallback_.expected_acceleration();
    return tau_;
  }
  const Eigen::VectorXd& x = s->x;
  tau_ = tau0_;
  tau_.noalias() += C_tau_ * x;
  tau_ = tau_.cwiseMax(-effort_).cwiseMin(effort_);
  vdot_ = tasks_.u();
  vdot_.noalias() += tasks_.B() * x.head<6>();
  fill_wrenches(x, frames, task, data.p_W_com);
  return tau_;
}

void QpWholeBodyController::fill_wrenches(const Eigen::VectorXd& x, const MeasuredFrames& frames,
                                          const WholeBodyTask& task, const Eigen::Vector3d& p_W_com) {
  wrenches_ = WrenchDistribution();
  double f_z_total = 0.0;
  for (int i = 0; i < 2; ++i) {
    FootWrench& fw = wrenches_.feet[i];
    fw.f_W = x.segment<3>(6 + 6 * i);
    fw.tau_W_sole = x.segment<3>(9 + 6 * i);
    const Eigen::Matrix3d& R = frames.X_W_sole[i].linear();
    const Eigen::Vector3d f_s = R.transpose() * fw.f_W, t_s = R.transpose() * fw.tau_W_sole;
    const Eigen::Vector3d p_s =
        f_s.z() > 1e-9 ? Eigen::Vector3d(-t_s.y() / f_s.z(), t_s.x() / f_s.z(), 0.0) : Eigen::Vector3d::Zero();
    fw.cop_W = (frames.X_W_sole[i] * p_s).head<2>();
    wrenches_.f_W_total += fw.f_W;
    f_z_total += std::max(fw.f_W.z(), 0.0);
  }
  for (int i = 0; i < 2; ++i) {
    FootWrench& fw = wrenches_.feet[i];
    fw.share = f_z_total > 0.0 ? std::max(fw.f_W.z(), 0.0) / f_z_total : 0.0;
    wrenches_.cop_W += fw.share * fw.cop_W;
  }
  if (f_z_total <= 0.0) wrenches_.cop_W = p_W_com.head<2>();
  wrenches_.cmp_saturated = (wrenches_.f_W_total - task.F_W).norm() > 0.01 * weight_;
}

}  // namespace dcmstress::control
