#include "dcmstress/control/walking_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dcmstress/control/angles.hpp"
#include "dcmstress/dcm/tracking.hpp"
#include "dcmstress/model/center_of_mass.hpp"
#include "dcmstress/model/configuration.hpp"
#include "dcmstress/model/dynamics.hpp"
#include "dcmstress/model/update.hpp"

namespace dcmstress::control {
namespace {

/// Yaw halfway between two yaws, on the circle.
double mid_yaw(double a, double b) { return a + 0.5 * wrap_angle(b - a); }

/// Ticks of the predictor's history: the delay at the shortest tick allowed (0.1 ms).
int history_capacity(const ControllerConfig& config) {
  if (!(config.assumed_latency > 0.0 && config.assumed_latency <= 1.0)) return 1;  // none, or refused below
  return static_cast<int>(std::ceil(config.assumed_latency / 1e-4)) + 1;
}

dcm::DcmIntegralConfig integral_config(const ControllerConfig& config) {
  dcm::DcmIntegralConfig c;
  if (config.kind != WholeBodyKind::Qp) return c;  // eq. (10) as the paper has it
  c.k_i = Eigen::Vector3d(config.qp.k_i_xy, config.qp.k_i_xy, config.qp.k_i_z);
  c.leak = config.qp.integral_leak;
  c.limit.setConstant(config.qp.integral_limit);
  return c;
}

}  // namespace

double heading_at(const dcm::FootstepPlan& plan, const dcm::Phase& phase, const dcm::Timing& timing) noexcept {
  const std::size_t i = phase.step, n = plan.size();
  if (phase.support == dcm::Support::Single) return plan[i].yaw;
  const double from = i == 0 ? mid_yaw(plan[0].yaw, plan[1].yaw) : plan[i].yaw;
  const double to = i + 2 >= n ? mid_yaw(plan[n - 2].yaw, plan[n - 1].yaw) : plan[i + 1].yaw;
  const double s = std::clamp(phase.t / timing.t_ds, 0.0, 1.0);
  return from + s * wrap_angle(to - from);
}

WalkingController::WalkingController(const model::Model& model, const ControllerConfig& config,
                                     const dcm::FootstepPlan& plan, const Eigen::VectorXd& q_nominal)
    : model_(model),
      config_(config),
      b_(std::sqrt(config.timing.dz / dcm::kGravity)),
      mass_(model.total_mass()),
      data_(model),
      mass_estimate_(mass_),
      force_filtered_(mass_ * dcm::kGravity),
      integrator_(integral_config(config)),
      pipeline_(config, plan),
      contacts_(config.contact, config.timing),
      q_predicted_(q_nominal),
      v_predicted_(Eigen::VectorXd::Zero(model.nv())),
      v_mid_(Eigen::VectorXd::Zero(model.nv())),
      history_(Eigen::MatrixXd::Zero(history_capacity(config), model.nv())),
      history_dt_(Eigen::VectorXd::Zero(history_capacity(config))) {
  if (!(config.assumed_latency >= 0.0 && config.assumed_latency <= 1.0))
    throw std::invalid_argument("WalkingController: assumed_latency must be in [0, 1] s");
  if (config.kind == WholeBodyKind::Qp) qp_.emplace(model, config, q_nominal);
  else id_.emplace(model, config, q_nominal);
}

// A sensing delay the controller is told of: the measured state is that
// old, and the torques of the ticks since then already act. The state is
// predicted through them, each with the acceleration its tick expected
// (docs/controller.md, "The QP whole-body controller").
void WalkingController::predict(double t, const Eigen::VectorXd& q_measured, const Eigen::VectorXd& v_measured) {
  const int capacity = static_cast<int>(history_dt_.size());
  if (last_t_) {  // the acceleration the last tick expected, over the time since
    history_.row(history_next_) = (qp_ ? qp_->expected_acceleration() : id_->expected_acceleration()).transpose();
    history_dt_[history_next_] = t - *last_t_;
    history_next_ = (history_next_ + 1) % capacity;
    history_size_ = std::min(history_size_ + 1, capacity);
  }
  const auto newest = [&](int j) { return (history_next_ - 1 - j + capacity) % capacity; };  // j = 0: the last
  int count = 0;  // the newest rows that fit in the delay
  for (double covered = 0.0; count < history_size_; ++count) {
    covered += history_dt_[newest(count)];
    if (covered > config_.assumed_latency + 1e-9) break;
  }
  q_predicted_ = q_measured;
  v_predicted_ = v_measured;
  for (int j = count - 1; j >= 0; --j) {  // oldest first
    const int k = newest(j);
    const double dt = history_dt_[k];
    v_mid_ = v_predicted_;
    v_mid_.noalias() += (0.5 * dt) * history_.row(k).transpose();
    model::integrate(model_, q_predicted_, v_mid_, dt, q_predicted_);
    v_predicted_.noalias() += dt * history_.row(k).transpose();
  }
}

// Integral action on the DCM error and the mass from the measured foot
// forces (docs/equations.md, "Integral DCM tracking").
void WalkingController::reject_model_error(double t, const Eigen::Vector3d& dcm_error_W, const Eigen::Vector3d& v_W_com,
                                           const std::array<double, 2>& normal_force, Eigen::Vector3d& v_W_cmd) {
  const double dt = last_t_ ? t - *last_t_ : 0.0;
  integrator_.update(dcm_error_W, dt);
  v_W_cmd += integrator_.vrp_offset(b_);
  // The feet carry m (g + a_z): both low-passed, the CoM's a_z from its velocity.
  const double force = normal_force[0] + normal_force[1];
  if (!(dt > 0.0) || force <= 0.2 * mass_ * dcm::kGravity) return;
  const double s = std::min(1.0, dt / config_.qp.weight_filter_time);
  force_filtered_ += s * (force - force_filtered_);
  accel_filtered_ += s * ((v_W_com.z() - last_v_com_z_) / dt - accel_filtered_);
  const double g_eff = dcm::kGravity + accel_filtered_;
  if (g_eff > 0.5 * dcm::kGravity) mass_estimate_ = std::clamp(force_filtered_ / g_eff, 0.5 * mass_, 2.0 * mass_);
}

const Eigen::VectorXd& WalkingController::tick(double t, const Eigen::VectorXd& q_measured,
                                               const Eigen::VectorXd& v_measured,
                                               const std::array<double, 2>& normal_force) {
  const bool delayed = config_.assumed_latency > 0.0;
  if (delayed) predict(t, q_measured, v_measured);
  const Eigen::VectorXd& q = delayed ? q_predicted_ : q_measured;
  const Eigen::VectorXd& v = delayed ? v_predicted_ : v_measured;
  model::update(model_, data_, q, v);
  model::mass_matrix(model_, data_);
  model::nonlinear_effects(model_, data_);
  if (qp_) qp_->measure(data_, frames_);
  else id_->measure(data_, frames_);
  const Eigen::Vector3d p_W_com = data_.p_W_com;
  const Eigen::Vector3d v_W_com = model::com_velocity(model_, data_);
  const Eigen::Vector3d xi_W = p_W_com + b_ * v_W_com;

  PipelineInput in;
  in.t = t;
  in.xi_W = xi_W;
  for (int i = 0; i < 2; ++i) {
    const Eigen::Isometry3d& X = frames_.X_W_sole[i];
    in.p_W_sole[i] = X.translation();
    in.yaw_sole[i] = yaw_of(X.linear());
  }
  const PipelineOutput& out = pipeline_.update(in);

  Eigen::Vector3d v_W_cmd = dcm::dcm_tracking_vrp(out.reference, xi_W, config_.gains.k_xi, b_);
  if (qp_) reject_model_error(t, xi_W - out.reference.xi_W, v_W_com, normal_force, v_W_cmd);
  last_t_ = t;
  last_v_com_z_ = v_W_com.z();
  WholeBodyTask task;
  task.F_W = dcm::desired_contact_force(p_W_com, v_W_cmd, mass_estimate_, b_);
  task.heading = heading_at(pipeline_.plan(), out.phase, config_.timing);
  task.contacts = contacts_.update(out.phase, pipeline_.plan(), normal_force);
  task.swing = out.swing;
  const Eigen::VectorXd& tau =
      qp_ ? qp_->compute(data_, q, v, frames_, task) : id_->compute(data_, q, v, frames_, task);
  const WrenchDistribution& wrenches = qp_ ? qp_->wrenches() : id_->wrenches();

  log_.t = t;
  log_.phase = out.phase;
  log_.p_W_com = p_W_com;
  log_.xi_W = xi_W;
  log_.xi_W_plan = out.planned.xi_W;
  log_.xi_W_ref = out.reference.xi_W;
  log_.v_W_ref = out.reference.v_W;
  log_.v_W_cmd = v_W_cmd;
  log_.p_W_sole = in.p_W_sole;
  for (int i = 0; i < 2; ++i) log_.R_W_sole[i] = frames_.X_W_sole[i].linear();
  log_.R_W_torso = frames_.X_W_torso.linear();
  for (int i = 0; i < 2; ++i) {
    log_.f_W_foot[i] = wrenches.feet[i].f_W;
    log_.cop_W_foot[i] = wrenches.feet[i].cop_W;
  }
  log_.dp = out.adjustment && out.adjustment->adjusted_footstep
                ? Eigen::Vector2d((out.adjustment->p_W_adjusted - out.adjustment->p_W_nominal).head<2>())
                : Eigen::Vector2d::Zero();
  log_.cmp_saturated = wrenches.cmp_saturated;
  return tau;
}

}  // namespace dcmstress::control
