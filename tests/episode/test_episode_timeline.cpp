// The timeline of an episode (no simulation): the walk and the push and
// swing-disturbance windows in episode time, against times worked out by
// hand from dcm::Timing; a step the walk lacks, an offset outside its phase
// and a swing disturbance in double support are input errors naming the
// perturbation; TORO's footstep plan starts from the feet of its nominal
// stance.

#include <catch2/catch.hpp>

#include <string>

#include "../input_error_message.hpp"
#include "dcmstress/episode/episode_spec.hpp"
#include "dcmstress/episode/episode_timeline.hpp"
#include "dcmstress/test/toro.hpp"

using namespace dcmstress::episode;
using dcmstress::dcm::Side;
using dcmstress::dcm::Support;
using dcmstress::test::input_error_message;

namespace {

// T_SS = 0.7 s, T_DS = 0.2 s (a step: 0.9 s), 1 s standing, 8 footsteps:
// steps 0 (its DS only) to 6; step i >= 1 starts at 0.2 + (i - 1) 0.9 s of
// walk time, its DS T_SS later; the rest begins at 0.2 + 6 x 0.9 = 5.6 s.
constexpr std::size_t kFootsteps = 8;

EpisodeSpec spec() {
  EpisodeSpec s;
  s.stand_time = 1.0;
  s.t_ss = 0.7;
  s.t_ds = 0.2;
  return s;
}

EpisodeSpec pushed(std::size_t step, Support support, double offset, double duration = 0.1) {
  EpisodeSpec s = spec();
  s.push = Push{};
  s.push->force.at = PhaseTime{step, support, offset};
  s.push->force.duration = duration;
  return s;
}

EpisodeSpec disturbed(std::size_t step, Support support, double offset, double duration = 0.05) {
  EpisodeSpec s = spec();
  s.swing_disturbance = SwingDisturbance{};
  s.swing_disturbance->force.at = PhaseTime{step, support, offset};
  s.swing_disturbance->force.duration = duration;
  return s;
}

std::string timeline_error(const EpisodeSpec& s) {
  return input_error_message([&] { episode_timeline(s, kFootsteps); });
}

}  // namespace

TEST_CASE("the walk starts after standing and ends when the rest begins", "[episode_timeline]") {
  const EpisodeTimeline t = episode_timeline(spec(), kFootsteps);
  CHECK(t.walk_start == 1.0);
  CHECK(t.walk_end == Approx(1.0 + 5.6));
  CHECK_FALSE(t.push);
  CHECK_FALSE(t.disturbance);
  CHECK(episode_timeline(spec(), 3).walk_end == Approx(1.0 + 0.2 + 0.9));
}

TEST_CASE("push and disturbance windows start at their phase instant and last their duration", "[episode_timeline]") {
  const EpisodeTimeline ss = episode_timeline(pushed(3, Support::Single, 0.05), kFootsteps);
  REQUIRE(ss.push);
  CHECK(ss.push->first == Approx(1.0 + 0.2 + 2 * 0.9 + 0.05));  // 3.05 s
  CHECK(ss.push->second == Approx(3.15));
  const EpisodeTimeline ds = episode_timeline(pushed(3, Support::Double, 0.1, 0.25), kFootsteps);
  REQUIRE(ds.push);
  CHECK(ds.push->first == Approx(1.0 + 0.2 + 2 * 0.9 + 0.7 + 0.1));  // 3.8 s
  CHECK(ds.push->second == Approx(4.05));
  const EpisodeTimeline first = episode_timeline(pushed(0, Support::Double, 0.05), kFootsteps);
  CHECK(first.push->first == Approx(1.05));  // the initial DS starts the walk
  const EpisodeTimeline last = episode_timeline(pushed(6, Support::Double, 0.1), kFootsteps);
  CHECK(last.push->first == Approx(1.0 + 0.2 + 5 * 0.9 + 0.7 + 0.1));  // the final DS, 6.5 s

  EpisodeSpec both = disturbed(2, Support::Single, 0.3);
  both.push = pushed(5, Support::Single, 0.0).push;
  const EpisodeTimeline t = episode_timeline(both, kFootsteps);
  REQUIRE(t.disturbance);
  CHECK(t.disturbance->first == Approx(1.0 + 0.2 + 0.9 + 0.3));  // 2.4 s
  CHECK(t.disturbance->second == Approx(2.45));
  REQUIRE(t.push);
  CHECK(t.push->first == Approx(1.0 + 0.2 + 4 * 0.9));
}

TEST_CASE("a step the walk lacks or an offset outside the phase is an input error", "[episode_timeline]") {
  CHECK(timeline_error(pushed(7, Support::Single, 0.05)) ==
        "push.at: step 7 does not exist in this walk: its single supports are steps 1 to 6");
  CHECK(timeline_error(pushed(0, Support::Single, 0.05)) ==
        "push.at: step 0 does not exist in this walk: its single supports are steps 1 to 6");
  CHECK(timeline_error(pushed(7, Support::Double, 0.05)) ==
        "push.at: step 7 does not exist in this walk: its double supports are steps 0 to 6");
  CHECK(timeline_error(pushed(3, Support::Single, 0.7)) == "push.at: 0.7 s into the phase is outside [0, 0.7) s");
  CHECK(timeline_error(pushed(3, Support::Double, 0.2)) == "push.at: 0.2 s into the phase is outside [0, 0.2) s");
  CHECK(timeline_error(pushed(3, Support::Single, -0.01)) == "push.at: -0.01 s into the phase is outside [0, 0.7) s");
  CHECK(timeline_error(disturbed(7, Support::Single, 0.3)) ==
        "swing_disturbance.at: step 7 does not exist in this walk: its single supports are steps 1 to 6");
  CHECK(timeline_error(disturbed(2, Support::Single, 0.75)) ==
        "swing_disturbance.at: 0.75 s into the phase is outside [0, 0.7) s");
}

TEST_CASE("a swing disturbance in double support is an input error", "[episode_timeline]") {
  CHECK(timeline_error(disturbed(2, Support::Double, 0.05)) == "swing_disturbance.at: must be a single support (SS)");
}

TEST_CASE("TORO's plan starts from the feet of its nominal stance", "[episode_timeline]") {
  const auto& toro = dcmstress::test::toro_assets();
  const double width = toro.config.stance.step_width;
  EpisodeSpec s;  // 10 steps of 0.15 m, left foot first
  const dcmstress::dcm::FootstepPlan plan = episode_plan(toro, s);
  REQUIRE(plan.size() == 2 + 10 + 1);
  CHECK(plan[0].side == Side::Left);
  CHECK(plan[0].p_W.isApprox(Eigen::Vector3d(0.0, 0.5 * width, 0.0), 1e-9));
  CHECK(plan[0].yaw == Approx(0.0).margin(1e-9));
  CHECK(plan[1].side == Side::Right);
  CHECK(plan[1].p_W.isApprox(Eigen::Vector3d(0.0, -0.5 * width, 0.0), 1e-9));
  CHECK(plan[2].p_W.x() == Approx(0.15));
  CHECK(plan[2].p_W.y() == Approx(0.5 * width));
  CHECK(plan[12].p_W.x() == Approx(1.5));
  CHECK(episode_timeline(s, plan.size()).walk_end == Approx(1.5 + 0.1 + 11 * 0.6));

  // A step width of the spec moves the steps, not the stance the walk starts from.
  s.step_width = 0.3;
  s.gait.steps = 2;
  const dcmstress::dcm::FootstepPlan wide = episode_plan(toro, s);
  REQUIRE(wide.size() == 2 + 2 + 1);
  CHECK(wide[0].p_W.y() == Approx(0.5 * width));
  CHECK(wide[1].p_W.y() == Approx(-0.5 * width));
  CHECK(wide[2].p_W.y() == Approx(0.15));
  CHECK(wide[3].p_W.y() == Approx(-0.15));
  CHECK(wide.capacity() > wide.size());  // room for footsteps the controller adds
}
