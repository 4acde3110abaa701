#pragma once
/// @file
/// The walking controller: one object per episode that turns the measured
/// state into joint torques every tick, through the seed paper's Fig. 1
/// pipeline (reference_pipeline.hpp) and the whole-body controller
/// (whole_body_controller.hpp).

#include <array>
#include <optional>

#include <Eigen/Core>

#include "dcmstress/control/contact_schedule.hpp"
#include "dcmstress/control/controller_config.hpp"
#include "dcmstress/control/qp_whole_body_controller.hpp"
#include "dcmstress/control/reference_pipeline.hpp"
#include "dcmstress/control/whole_body_controller.hpp"
#include "dcmstress/dcm/dcm_integrator.hpp"
#include "dcmstress/dcm/footstep_plan.hpp"
#include "dcmstress/model/data.hpp"
#include "dcmstress/model/model.hpp"

namespace dcmstress::control {

/// What one tick measured and decided, for logs and metrics.
struct TickLog {
  double t = 0.0;  ///< s, walk time
  dcm::Phase phase;
  Eigen::Vector3d p_W_com = Eigen::Vector3d::Zero();    ///< m
  Eigen::Vector3d xi_W = Eigen::Vector3d::Zero();       ///< m, measured DCM
  Eigen::Vector3d xi_W_plan = Eigen::Vector3d::Zero();  ///< m, planned DCM
  Eigen::Vector3d xi_W_ref = Eigen::Vector3d::Zero();   ///< m, reference DCM (after push/stumble recovery)
  Eigen::Vector3d v_W_ref = Eigen::Vector3d::Zero();    ///< m, reference VRP
  Eigen::Vector3d v_W_cmd = Eigen::Vector3d::Zero();    ///< m, commanded VRP (eq. (10))
  std::array<Eigen::Vector3d, 2> p_W_sole{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< m
  std::array<Eigen::Matrix3d, 2> R_W_sole{Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()};
  Eigen::Matrix3d R_W_torso = Eigen::Matrix3d::Identity();  ///< measured torso orientation
  std::array<Eigen::Vector3d, 2> f_W_foot{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};    ///< N, commanded
  std::array<Eigen::Vector2d, 2> cop_W_foot{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  ///< m, commanded CoP
  Eigen::Vector2d dp = Eigen::Vector2d::Zero();  ///< m, footstep adjustment after clamping
  bool cmp_saturated = false;
};

class WalkingController {
 public:
  /// q_nominal: the nominal stance (7 + n), held by the posture task.
  /// @throws std::invalid_argument / std::length_error on an invalid config or plan.
  WalkingController(const model::Model& model, const ControllerConfig& config, const dcm::FootstepPlan& plan,
                    const Eigen::VectorXd& q_nominal);
  WalkingController(const WalkingController&) = delete;
  WalkingController& operator=(const WalkingController&) = delete;

  /// One control tick at walk time t (the plan's time; < 0 before the walk):
  /// the measured q (7 + n), v (6 + n), normal_force of the left and right
  /// foot, N. With config.assumed_latency > 0 the state is predicted through
  /// it first. Returns the joint torques (n). Allocation-free.
  const Eigen::VectorXd& tick(double t, const Eigen::VectorXd& q_measured, const Eigen::VectorXd& v_measured,
                              const std::array<double, 2>& normal_force);

  const TickLog& log() const noexcept { return log_; }
  const PipelineOutput& pipeline_output() const noexcept { return pipeline_.output(); }
  const ReferencePipeline& pipeline() const noexcept { return pipeline_; }
  double mass() const noexcept { return mass_; }
  /// kg, the mass the DCM law's force uses: the model's, or under the QP
  /// controller the estimate from the measured foot forces and the CoM's
  /// vertical acceleration (docs/equations.md, "Integral DCM tracking").
  double mass_estimate() const noexcept { return mass_estimate_; }
  /// The QP controller's statistics, or nullptr under the inverse-dynamics controller.
  const QpStatistics* qp_statistics() const noexcept { return qp_ ? &qp_->statistics() : nullptr; }

 private:
  void predict(double t, const Eigen::VectorXd& q_measured, const Eigen::VectorXd& v_measured);
  void reject_model_error(double t, const Eigen::Vector3d& dcm_error_W, const Eigen::Vector3d& v_W_com,
                          const std::array<double, 2>& normal_force, Eigen::Vector3d& v_W_cmd);

  const model::Model& model_;
  ControllerConfig config_;
  double b_;
  double mass_;
  model::Data data_;
  double mass_estimate_;
  double force_filtered_;          ///< N, low-passed total normal force of the feet
  double accel_filtered_ = 0.0;    ///< m/s^2, low-passed vertical CoM acceleration
  double last_v_com_z_ = 0.0;      ///< m/s
  dcm::DcmIntegrator integrator_;  ///< zero gains under the inverse-dynamics controller
  std::optional<double> last_t_;
  ReferencePipeline pipeline_;
  ContactSchedule contacts_;
  std::optional<WholeBodyController> id_;    ///< config.kind == InverseDynamics
  std::optional<QpWholeBodyController> qp_;  ///< config.kind == Qp
  MeasuredFrames frames_;
  TickLog log_;
  Eigen::VectorXd q_predicted_, v_predicted_, v_mid_;  ///< the state through assumed_latency
  Eigen::MatrixXd history_;     ///< expected accelerations of the last ticks (ring, one row a tick)
  Eigen::VectorXd history_dt_;  ///< s, the time each row acted
  int history_next_ = 0;        ///< the row the next tick writes
  int history_size_ = 0;        ///< rows filled
};

/// rad, the torso heading of the phase: the stance foot's yaw in single
/// support, turning linearly from one stance foot to the next in double
/// support (the midpoints of both feet before and after the walk).
double heading_at(const dcm::FootstepPlan& plan, const dcm::Phase& phase, const dcm::Timing& timing) noexcept;

}  // namespace dcmstress::control
