// A walking-controller tick allocates nothing: malloc itself is interposed and
// counted (operator new and Eigen both end in malloc), over every phase of a
// walk, with footstep adjustments and touchdowns.

#include <catch2/catch.hpp>

#include <atomic>
#include <cstddef>
#include <vector>

#include "dcmstress/episode/episode_spec.hpp"
#include "dcmstress/robot/robot_assets.hpp"
#include "dcmstress/control/gait.hpp"
#include "dcmstress/control/walking_controller.hpp"

extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_calloc(std::size_t n, std::size_t size);
extern "C" void* __libc_realloc(void* p, std::size_t size);

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
/// Counts one allocation; a debugger can break here to see who allocates.
[[gnu::noinline]] void counted_allocation() { g_allocations.fetch_add(1, std::memory_order_relaxed); }
void count() {
  if (g_counting.load(std::memory_order_relaxed)) counted_allocation();
}
}  // namespace

extern "C" void* malloc(std::size_t size) {
  count();
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t n, std::size_t size) {
  count();
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t size) {
  count();
  return __libc_realloc(p, size);
}

using namespace dcmstress;

TEST_CASE("the malloc counter sees allocations", "[allocation]") {
  g_counting = true;
  const long before = g_allocations.load();
  std::vector<double> v(1000);
  Eigen::VectorXd x(100);
  g_counting = false;
  CHECK(g_allocations.load() - before >= 2);
  CHECK(v.size() + x.size() == 1100);
}

TEST_CASE("a walking controller tick allocates nothing", "[allocation]") {
  const robot::RobotAssets robot = robot::load_robot_assets("robots/toro");
  control::GaitSpec gait;
  gait.steps = 4;
  gait.step_width = robot.config.stance.step_width;
  const control::ControllerConfig config = robot::controller_config(robot.config, 0.5, 0.1, {});
  const dcm::Footstep left{Eigen::Vector3d(0, 0.113, 0), 0.0, dcm::Side::Left};
  const dcm::Footstep right{Eigen::Vector3d(0, -0.113, 0), 0.0, dcm::Side::Right};
  const dcm::FootstepPlan plan = control::plan_gait(gait, left, right, 2);
  control::WalkingController controller(robot.model, config, plan, robot.q_nominal);

  Eigen::VectorXd q = robot.q_nominal, v = Eigen::VectorXd::Zero(robot.model.nv());
  v[0] = 0.3;  // a DCM error that makes the stepping strategy move footsteps
  controller.tick(-0.5, q, v, {400.0, 400.0});
  double max_dp = 0.0;
  int touchdowns = 0;
  g_counting = true;
  const long before = g_allocations.load();
  for (double t = -0.5; t < controller.pipeline().duration() + 0.5; t += 1e-3) {
    controller.tick(t, q, v, {400.0, 400.0});
    max_dp = std::max(max_dp, controller.log().dp.norm());
    touchdowns += controller.pipeline_output().touchdown ? 1 : 0;
  }
  const long allocations = g_allocations.load() - before;
  g_counting = false;
  CHECK(allocations == 0);
  CHECK(max_dp > 0.05);
  CHECK(touchdowns == gait.steps + 1);
}
