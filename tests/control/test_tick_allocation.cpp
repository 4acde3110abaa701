// A walking-controller tick allocates nothing: tests/support's allocation
// counter counts every operator new and malloc (Eigen allocates with
// malloc), over every phase of a walk, with footstep adjustments and
// touchdowns.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "dcmstress/control/gait.hpp"
#include "dcmstress/control/reference_pipeline.hpp"
#include "dcmstress/control/walking_controller.hpp"
#include "dcmstress/test/allocation_counter.hpp"
#include "dcmstress/test/toro.hpp"

using namespace dcmstress;

TEST_CASE("the malloc counter sees allocations", "[allocation]") {
  const test::AllocationScope allocations;
  std::vector<double> v(1000);
  Eigen::VectorXd x(100);
  CHECK(allocations.count() >= (test::kAllocationCounting ? 2 : 0));
  CHECK(v.size() + x.size() == 1100);
}

TEST_CASE("a walking controller tick allocates nothing", "[allocation]") {
  const control::WholeBodyKind kind = GENERATE(control::WholeBodyKind::InverseDynamics, control::WholeBodyKind::Qp);
  const double latency = GENERATE(0.0, 0.02);  // s, the delay the controller predicts through
  INFO(control::to_string(kind) << ", assumed latency " << latency << " s");
  const test::RobotAssets& robot = test::toro_assets();
  control::GaitSpec gait;
  gait.steps = 4;
  gait.step_width = robot.config.stance.step_width;
  control::ControllerConfig config = test::toro_controller_config(0.5, 0.1, {});
  config.kind = kind;
  config.assumed_latency = latency;
  const dcm::Footstep left{Eigen::Vector3d(0, 0.5 * gait.step_width, 0), 0.0, dcm::Side::Left};
  const dcm::Footstep right{Eigen::Vector3d(0, -0.5 * gait.step_width, 0), 0.0, dcm::Side::Right};
  const dcm::FootstepPlan plan = control::plan_gait(gait, left, right, 2);
  control::WalkingController controller(robot.model, config, plan, robot.q_nominal);

  Eigen::VectorXd q = robot.q_nominal, v = Eigen::VectorXd::Zero(robot.model.nv());
  v[0] = 0.3;  // a DCM error that makes the stepping strategy move footsteps
  controller.tick(-0.5, q, v, {400.0, 400.0});
  double max_dp = 0.0;
  int touchdowns = 0;
  long allocations = 0;
  {
    const test::AllocationScope scope;
    for (double t = -0.5; t < controller.pipeline().duration() + 0.5; t += 1e-3) {
      controller.tick(t, q, v, {400.0, 400.0});
      max_dp = std::max(max_dp, controller.log().dp.norm());
      touchdowns += controller.pipeline_output().touchdown ? 1 : 0;
    }
    allocations = scope.count();
  }
  CHECK(allocations == 0);
  CHECK(max_dp > 0.05);
  CHECK(touchdowns == gait.steps + 1);
}

TEST_CASE("a reference pipeline tick with a given swing error and reference_at allocate nothing", "[allocation]") {
  control::GaitSpec gait;
  gait.steps = 4;
  gait.step_width = 0.2;
  const control::ControllerConfig config = test::toro_controller_config(0.5, 0.1, {});
  const dcm::FootstepPlan plan = control::plan_gait(gait, {Eigen::Vector3d(0, 0.1, 0), 0.0, dcm::Side::Left},
                                                    {Eigen::Vector3d(0, -0.1, 0), 0.0, dcm::Side::Right}, 2);
  control::ReferencePipeline pipeline(config, plan);
  control::PipelineInput in;
  in.p_W_sole = {plan[0].p_W, plan[1].p_W};
  in.swing_error_W = Eigen::Vector2d(0.01, 0.0);
  double sum = 0.0;
  long allocations = 0;
  {
    const test::AllocationScope scope;
    for (double t = -0.5; t < pipeline.duration() + 0.5; t += 1e-3) {
      in.t = t;
      in.xi_W = pipeline.planned_generator().evaluate(t).xi_W + Eigen::Vector3d(-0.05, 0, 0);
      pipeline.update(in);
      sum += pipeline.reference_at(t + 1e-3).v_W.x();
    }
    allocations = scope.count();
  }
  CHECK(allocations == 0);
  CHECK(std::isfinite(sum));
}
