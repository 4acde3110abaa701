#include "dcmstress/episode/episode_run.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "body_meter.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/sim/simulator.hpp"
#include "episode_meter.hpp"
#include "episode_rules.hpp"
#include "foot_meter.hpp"
#include "sensor_model.hpp"
#include "truth_probe.hpp"
#include "world_builder.hpp"

namespace dcmstress::episode {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

/// The episode-time window of the earliest perturbation's start, and the end of the last one (-1: none).
struct PerturbationSpan {
  std::optional<double> first_start;
  double last_end = -1.0;
};

PerturbationSpan perturbation_span(const EpisodeTimeline& timeline) {
  PerturbationSpan span;
  for (const auto& window : {timeline.push, timeline.disturbance}) {
    if (!window) continue;
    span.first_start = std::min(span.first_start.value_or(window->first), window->first);
    span.last_end = std::max(span.last_end, window->second);
  }
  return span;
}

}  // namespace

EpisodeSpec prefix_of(EpisodeSpec spec) {
  spec.push.reset();
  spec.swing_disturbance.reset();
  return spec;
}

long shared_steps(const robot::RobotAssets& robot, const EpisodeSpec& member) {
  if (!sim::simulates_whole_body(member.engine)) return 0;
  try {
    const dcm::Timing timing = timing_of(robot, member);
    dcm::validate(timing);
    const EpisodeTimeline timeline = episode_timeline(member, episode_plan(robot, member).size());
    const PerturbationSpan span = perturbation_span(timeline);
    if (!span.first_start) return 0;
    const double dt = robot.config.sim.dt;
    const long k = std::max(0L, static_cast<long>(std::floor(*span.first_start / dt)) - 1);
    // The judgement is checked before each step: it must come after every shared one.
    if (!(static_cast<double>(k + 1) * dt < judgement(member, timeline, span.last_end).t)) return 0;
    return k;
  } catch (const std::exception&) {
    return 0;
  }
}

/// What the run builds from its prefix; any of it may throw for the spec.
struct Built {
  Built(const robot::RobotAssets& robot, const EpisodeSpec& prefix)
      : timing(timing_of(robot, prefix)),
        plan(valid_plan(robot, prefix, timing)),
        timeline(episode_timeline(prefix, plan.size())),
        sim_config(sim_config_of(robot, prefix)),
        sim(*robot.urdf, sim_config, world_of(robot, prefix, plan), body_error_of(robot, prefix)),
        controller(robot.model, controller_config_of(robot, prefix), plan, robot.q_nominal),
        meter(prefix, timeline),
        body(robot),
        feet(kLoadedWeightFraction * robot.model.total_mass() * -robot.config.sim.gravity_W.z(),
             controller_config_of(robot, prefix).contact.touchdown_force, plan.size()) {
    sim.reset(robot.q_nominal, Eigen::VectorXd::Zero(robot.model.nv()));
    sensors.emplace(prefix.sensing, prefix.seed, prefix.stream, sim_config.dt, sim.sense());
    if (sensors->active()) truth.emplace(robot.model, controller_config_of(robot, prefix));
  }

  static dcm::FootstepPlan valid_plan(const robot::RobotAssets& robot, const EpisodeSpec& spec,
                                      const dcm::Timing& timing) {
    dcm::validate(timing);
    return episode_plan(robot, spec);
  }

  static control::ControllerConfig controller_config_of(const robot::RobotAssets& robot, const EpisodeSpec& spec) {
    control::ControllerConfig config = robot::controller_config(robot.config, spec.t_ss, spec.t_ds, spec.strategy);
    config.swing.apex_height = spec.swing_apex;
    if (spec.controller) config.kind = *spec.controller;
    return config;
  }

  dcm::Timing timing;
  dcm::FootstepPlan plan;
  EpisodeTimeline timeline;  ///< the prefix's, then the member's
  sim::SimConfig sim_config;
  sim::Simulator sim;
  control::WalkingController controller;
  EpisodeMeter meter;
  BodyMeter body;
  FootMeter feet;
  std::optional<SensorModel> sensors;  ///< what the controller measures, from the standing state on
  std::optional<TruthProbe> truth;     ///< what the meters measure when that is off the truth (else none)
};

struct EpisodeRun::State {
  State(const robot::RobotAssets& r, const EpisodeSpec& p) : robot(r), prefix(prefix_of(p)) {
    try {
      built.emplace(robot, prefix);
    } catch (...) {
      failure = std::current_exception();
      ended = true;
    }
  }

  /// The control loop: ticks until `until` steps have run or the episode ends.
  void run(long until, double judge_t, const char* judge_reason) {
    Built& b = *built;
    try {
      while (!ended && steps < until) {
        const sim::RobotState state = b.sim.sense();
        const sim::RobotState& seen = b.sensors->active() ? b.sensors->observe(state) : state;
        const double t = state.t;
        const Eigen::VectorXd& tau =
            b.controller.tick(t - prefix.stand_time, seen.q, seen.v, {seen.feet[0].f_W.z(), seen.feet[1].f_W.z()});
        const control::TickLog& log = b.controller.log();
        if (!tau.allFinite() || !state.q.allFinite() || !state.v.allFinite()) {
          result.outcome = Outcome::Error;
          result.reason = "non-finite state or torques";
          result.end_time = t;
          ended = true;
          break;
        }
        // The metrics are the truth's; without sensing the controller's log is the truth.
        const control::TickLog& measured = b.truth ? b.truth->measure(log, state) : log;
        const std::optional<control::Touchdown>& touchdown =
            b.truth ? b.truth->touchdown(b.controller.pipeline_output().touchdown, b.controller.pipeline().plan())
                    : b.controller.pipeline_output().touchdown;
        b.meter.tick(t, measured.xi_W, measured.xi_W_ref, measured.xi_W_plan, measured.dp, touchdown, result);
        if (observer) observer->on_tick(tick_record(t, log, state, b.timeline));
        if (t >= judge_t) {
          const bool settled = b.meter.settled(t);
          result.outcome = settled ? Outcome::Recovered : Outcome::Fell;
          result.reason = settled ? judge_reason : "dcm_error";
          result.end_time = t;
          ended = true;
          break;
        }
        b.body.tick(measured, state, tau, b.sim_config.dt);
        if (!prefix.world_is_default())
          b.feet.tick(t, b.controller.pipeline_output().phase, b.plan, measured.p_W_sole, state);
        b.sim.set_joint_torques(tau);
        b.sim.step();
        ++steps;
        if (const auto& fall = b.sim.fall()) {
          record_fall(*fall, result);
          ended = true;
          break;
        }
      }
    } catch (const std::exception& e) {
      result.outcome = Outcome::Error;
      result.reason = e.what();
      result.end_time = b.sim.time();
      ended = true;
    }
  }

  /// The member's forces, in run_episode's order of checks.
  void add_perturbations(const EpisodeSpec& perturbed) {
    Built& b = *built;
    if (perturbed.push) {
      check_perturbation(perturbed.push->force, "push");
      const double t0 = b.timeline.push->first;
      b.sim.add_link_force(
          sim::LinkForce::from_impulse(perturbed.push->link, perturbed.push->force.point,
                                       impulse_W(perturbed.push->force, b.plan, b.timing, t0 - perturbed.stand_time),
                                       t0, perturbed.push->force.duration));
    }
    if (perturbed.swing_disturbance) {
      const SwingDisturbance& d = *perturbed.swing_disturbance;
      check_perturbation(d.force, "swing_disturbance");
      const double t0 = b.timeline.disturbance->first;
      const bool left = b.plan[d.force.at.step + 1].side == dcm::Side::Left;
      const robot::FootConfig& foot = left ? robot.config.feet.left : robot.config.feet.right;
      b.sim.add_link_force(sim::LinkForce::from_impulse(foot.link, d.at_sole ? foot.sole_offset : d.force.point,
                                                        impulse_W(d.force, b.plan, b.timing, t0 - perturbed.stand_time),
                                                        t0, d.force.duration));
    }
  }

  const robot::RobotAssets& robot;
  EpisodeSpec prefix;
  std::optional<Built> built;
  std::exception_ptr failure;  ///< what building the prefix threw, raised by branch()
  long steps = 0;
  bool ended = false;
  bool branched = false;
  std::optional<EpisodeSpec> member;  ///< set once branch() has succeeded
  Judgement judge;
  EpisodeObserver* observer = nullptr;
  bool finished = false;
  EpisodeResult result;
};

EpisodeRun::EpisodeRun(const robot::RobotAssets& robot, const EpisodeSpec& prefix) {
  if (!sim::simulates_whole_body(prefix.engine))
    throw std::invalid_argument("EpisodeRun: the reduced-model engine runs through run_episode");
  state_ = std::make_unique<State>(robot, prefix);
}

EpisodeRun::~EpisodeRun() = default;

void EpisodeRun::advance_to(long steps) {
  State& s = *state_;
  if (s.branched) throw std::logic_error("EpisodeRun::advance_to: the run is already branched");
  if (s.built) s.run(steps, kNever, "");
}

long EpisodeRun::steps() const noexcept { return state_->steps; }

void EpisodeRun::branch(const EpisodeSpec& member, EpisodeObserver* observer) {
  State& s = *state_;
  if (s.branched) throw std::logic_error("EpisodeRun::branch: the run is already branched");
  if (!(prefix_of(member) == s.prefix))
    throw std::logic_error("EpisodeRun::branch: the member's prefix is not the run's");
  if (s.steps > shared_steps(s.robot, member))
    throw std::logic_error("EpisodeRun::branch: " + std::to_string(s.steps) +
                           " steps run, more than the member can share");
  s.branched = true;
  if (s.failure) std::rethrow_exception(s.failure);
  Built& b = *s.built;
  b.timeline = episode_timeline(member, b.plan.size());
  s.add_perturbations(member);
  const PerturbationSpan span = perturbation_span(b.timeline);
  s.judge = judgement(member, b.timeline, span.last_end);
  b.meter.perturbed_from(span.first_start);
  s.observer = observer;
  if (observer) observer->on_start(b.timeline);
  s.member = member;
}

EpisodeResult EpisodeRun::finish() {
  State& s = *state_;
  if (!s.member || s.finished) throw std::logic_error("EpisodeRun::finish: needs one branch() before it, once");
  s.finished = true;
  Built& b = *s.built;
  s.run(std::numeric_limits<long>::max(), s.judge.t, s.judge.reason);
  b.meter.finish(s.result);
  b.body.finish(s.result);
  s.result.swing_touchdown_error_x = swing_touchdown_error_x(*s.member, s.result);
  s.result.controller = s.member->controller.value_or(s.robot.config.controller_kind);
  if (!s.member->world_is_default()) {
    s.result.indicators.max_foot_slip = b.feet.max_slip();
    if (const auto k = perturbed_footstep(*s.member))
      s.result.indicators.touchdown_advance = touchdown_advance(s.result, *k, b.feet.t_contact(*k));
  }
  return std::move(s.result);
}

}  // namespace dcmstress::episode
