#pragma once
/// @file
/// The QP whole-body controller (docs/controller.md, "The QP whole-body
/// controller"): one quadratic program per tick over the floating base's
/// acceleration a_b and the contact wrenches of both feet,
///   x = [a_b (6); w_left (6); w_right (6)],   w = [f_W; tau_W_sole],
/// with the joint accelerations vdot = u + B a_b of the kinematic tasks
/// (task_accelerations.hpp), so that
///   tau = (M (u + B a_b) + h)_joints - sum_feet J_sole,j^T w_foot
/// is affine in x.
///
/// Equalities: the floating-base rows of M vdot + h = S^T tau + sum J^T w.
/// Inequalities, per foot in its sole frame: the normal force within
/// [f_min, share_limit F_z] (a foot of share 0 carries nothing), a friction
/// pyramid inscribed in the cone of the configured friction, the centre of
/// pressure inside the sole polygon shrunk by a margin (cop_margin; a tick
/// whose force that leaves more than saturation_force short is solved again
/// with saturated_cop_margin: the ankle strategy may use the whole sole when
/// it must), a yaw-torque bound;
/// and every joint torque within a fraction of its URDF effort.
/// Cost, each residual divided by its scale: the total contact force against
/// the DCM law's F_W, the torso orientation PD, the torques, each foot's
/// moment about its sole centre, and the leg joints' accelerations against
/// the posture PD (which keeps the legs away from straight).
///
/// Fallback: if the QP is not solved (infeasible torque limits, typically),
/// it is solved again without them; if that fails too, the inverse-dynamics
/// controller's torques are used. Both count in the controller's statistics.

#include <array>

#include <Eigen/Core>

#include "dcmstress/control/controller_config.hpp"
#include "dcmstress/control/task_accelerations.hpp"
#include "dcmstress/control/whole_body_controller.hpp"
#include "dcmstress/control/wrench_distribution.hpp"
#include "dcmstress/model/data.hpp"
#include "dcmstress/model/model.hpp"
#include "dcmstress/qp/problem.hpp"
#include "dcmstress/qp/solver.hpp"

namespace dcmstress::control {

/// How the QP fared over the controller's life.
struct QpStatistics {
  long ticks = 0;                ///< compute() calls
  long saturated = 0;            ///< ticks solved again with the saturated CoP margin
  long without_torque_rows = 0;  ///< ticks solved only after the torque limits were dropped
  long fallback = 0;             ///< ticks that used the inverse-dynamics controller
  int max_iterations = 0;        ///< largest active-set changes of one solve
};

class QpWholeBodyController {
 public:
  static constexpr int kVariables = 18;

  /// As WholeBodyController's. @throws std::invalid_argument as it, or if a
  /// foot polygon does not contain the margin-shrunk origin.
  QpWholeBodyController(const model::Model& model, const ControllerConfig& config, const Eigen::VectorXd& q_posture);

  void measure(const model::Data& data, MeasuredFrames& frames) const { tasks_.measure(data, frames); }

  /// Joint torques (n) for the task; data must hold model::update,
  /// model::mass_matrix and model::nonlinear_effects at (q, v).
  /// Allocation-free.
  const Eigen::VectorXd& compute(const model::Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                 const MeasuredFrames& frames, const WholeBodyTask& task);

  /// The contact wrenches of the last compute(); cmp_saturated: the total
  /// force differs from the one asked for by more than 1 % of the weight.
  const WrenchDistribution& wrenches() const noexcept { return wrenches_; }
  /// The acceleration (layout of v) the last compute() expects.
  const Eigen::VectorXd& expected_acceleration() const noexcept { return vdot_; }
  const QpStatistics& statistics() const noexcept { return stats_; }
  /// The QP solution of the last compute().
  const qp::Solution& solution() const noexcept { return solver_.solution(); }

 private:
  void build(const model::Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const MeasuredFrames& frames,
             const WholeBodyTask& task);
  void add_cost(int rows, double weight) noexcept;
  void set_cop_rows(const MeasuredFrames& frames, double margin) noexcept;
  bool force_met(const Eigen::VectorXd& x, const WholeBodyTask& task) const noexcept;
  void fill_wrenches(const Eigen::VectorXd& x, const MeasuredFrames& frames, const WholeBodyTask& task,
                     const Eigen::Vector3d& p_W_com);

  const model::Model& model_;
  QpConfig config_;
  double weight_;  ///< N, m g
  double friction_;
  double torsion_radius_;
  TaskAccelerations tasks_;
  WholeBodyController fallback_;
  std::array<dcm::ConvexPolygon, 2> polygons_;
  std::array<int, 2> cop_first_{0, 0};   ///< first CoP edge row of each foot
  std::array<int, 2> cone_first_{0, 0};  ///< first inequality row of each foot's cone
  int torque_first_ = 0;                 ///< first inequality row of the torque limits
  Eigen::VectorXd effort_;               ///< N m (size n)
  qp::Problem problem_;
  qp::Solver solver_;
  Eigen::MatrixXd A_;      ///< cost rows workspace (max(n, 12) x 18)
  Eigen::VectorXd b_;      ///< cost targets workspace
  Eigen::MatrixXd C_tau_;  ///< n x 18: d tau / d x
  Eigen::VectorXd tau0_;   ///< N m, tau at x = 0 (size n)
  Eigen::VectorXd vdot_;   ///< (size 6 + n)
  Eigen::VectorXd tau_;    ///< N m (size n)
  WrenchDistribution wrenches_;
  QpStatistics stats_;
};

}  // namespace dcmstress::control
