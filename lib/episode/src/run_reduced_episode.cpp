#include "run_reduced_episode.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dcmstress/control/reference_pipeline.hpp"
#include "dcmstress/control/side.hpp"
#include "dcmstress/control/walking_controller.hpp"
#include "dcmstress/dcm/tracking.hpp"
#include "dcmstress/episode/engine_support.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/sim/lip_world.hpp"
#include "episode_meter.hpp"
#include "episode_rules.hpp"
#include "lip_model.hpp"

namespace dcmstress::episode {
namespace {

bool same_phase(const dcm::Phase& a, const dcm::Phase& b) { return a.step == b.step && a.support == b.support; }

void check_link(const robot::RobotAssets& robot, const std::string& link, const char* key) {
  if (!robot.model.find_frame(link)) throw InputError(std::string(key) + ": the robot has no link '" + link + "'");
}

/// N, the force of the ground on each foot that gives the pendulum its VRP:
/// F = (m / b^2)(x - v) + m g, all on the stance foot in single support and,
/// in double support, shared by where the VRP lies between the two soles.
void foot_forces(const sim::LipWorld& world, std::vector<sim::FootContact>& feet) {
  const sim::LipConfig& c = world.config();
  const Eigen::Vector2d v = world.vrp_W();
  Eigen::Vector3d F;
  F << c.mass / (world.b() * world.b()) * (world.p_W_com().head<2>() - v), c.mass * c.gravity;
  std::array<double, 2> share{world.in_contact(0) ? 1.0 : 0.0, world.in_contact(1) ? 1.0 : 0.0};
  if (world.in_contact(0) && world.in_contact(1)) {
    const Eigen::Vector2d a = world.foot(0).p_W, ab = world.foot(1).p_W - a;
    const double s = std::clamp((v - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    share = {1.0 - s, s};
  }
  for (int i = 0; i < 2; ++i) {
    sim::FootContact& foot = feet[static_cast<std::size_t>(i)];
    foot.in_contact = world.in_contact(i);
    foot.num_points = foot.in_contact ? 4 : 0;
    foot.f_W = share[static_cast<std::size_t>(i)] * F;
    foot.p_W_cop = foot.in_contact ? Eigen::Vector3d(v.x(), v.y(), 0.0) : Eigen::Vector3d::Zero();
  }
}

}  // namespace

EpisodeResult run_reduced_episode(const robot::RobotAssets& robot, const EpisodeSpec& spec, EpisodeObserver* observer) {
  if (sim::simulates_whole_body(spec.engine)) {
    throw std::invalid_argument("run_reduced_episode: the spec's engine simulates the whole body");
  }
  check_engine_support(spec, "");
  const dcm::Timing timing = timing_of(robot, spec);
  dcm::validate(timing);
  const dcm::FootstepPlan plan = episode_plan(robot, spec);
  const EpisodeTimeline timeline = episode_timeline(spec, plan.size());

  control::ControllerConfig config = robot::controller_config(robot.config, spec.t_ss, spec.t_ds, spec.strategy);
  config.swing.apex_height = spec.swing_apex;
  control::ReferencePipeline pipeline(config, plan);

  // The pendulum starts at rest on the planned DCM of its first tick, both
  // feet on their planned footsteps.
  sim::LipWorld world(lip_config(robot, config));
  const double b = world.b();
  const double dt = world.config().dt;
  const double ground_z = plan[0].p_W.z();
  std::array<sim::LipFoot, 2> feet;
  for (std::size_t k = 0; k < 2; ++k) {
    feet[static_cast<std::size_t>(control::side_index(plan[k].side))] = {plan[k].p_W.head<2>(), plan[k].yaw};
  }
  world.reset(pipeline.planned_generator().evaluate(-spec.stand_time).xi_W.head<2>(), Eigen::Vector2d::Zero(), feet);

  double last_perturbation_end = -1.0;
  if (spec.push) {
    check_perturbation(spec.push->force, "push");
    check_link(robot, spec.push->link, "push.link");
    const auto [t0, t1] = *timeline.push;
    world.add_link_force(sim::LinkForce::from_impulse(spec.push->link, spec.push->force.point,
                                                      impulse_W(spec.push->force, plan, timing, t0 - spec.stand_time),
                                                      t0, spec.push->force.duration));
    last_perturbation_end = t1;
  }
  if (spec.swing_disturbance) {
    const SwingDisturbance& d = *spec.swing_disturbance;
    check_perturbation(d.force, "swing_disturbance");
    const auto [t0, t1] = *timeline.disturbance;
    const bool left = plan[d.force.at.step + 1].side == dcm::Side::Left;
    const robot::FootConfig& foot = left ? robot.config.feet.left : robot.config.feet.right;
    world.add_link_force(sim::LinkForce::from_impulse(
        foot.link, foot.sole_offset, impulse_W(d.force, plan, timing, t0 - spec.stand_time), t0, d.force.duration));
    last_perturbation_end = std::max(last_perturbation_end, t1);
  }

  const Judgement judge = judgement(spec, timeline, last_perturbation_end);
  EpisodeMeter meter(spec, timeline);

  control::TickLog log;
  sim::RobotState state;
  state.feet.resize(2);
  if (observer) observer->on_start(timeline);
  EpisodeResult result;
  result.controller = robot.config.controller_kind;  // configured; the pendulum has none
  std::optional<dcm::Phase> last_phase;
  try {
    for (;;) {
      const double t = world.time();
      const double t_walk = t - spec.stand_time;
      const Eigen::Vector3d xi_W = world.xi_W();
      if (!xi_W.allFinite()) {
        result.outcome = Outcome::Error;
        result.reason = "non-finite state";
        result.end_time = t;
        break;
      }
      // Contacts switch at the phase boundaries: the swing foot lands where it
      // was sent (plus its swing error) when the double support begins, and
      // lifts off when the single support begins.
      const dcm::Phase phase = pipeline.planned_generator().phase(t_walk);
      const bool new_phase = last_phase && !same_phase(*last_phase, phase);
      int lifting = -1;
      if (new_phase && phase.support == dcm::Support::Double && last_phase->support == dcm::Support::Single) {
        const dcm::Footstep& landing = pipeline.plan()[phase.step + 1];
        world.land_foot(control::side_index(landing.side), {pipeline.output().p_W_swing_target.head<2>(), landing.yaw});
      } else if (new_phase && phase.support == dcm::Support::Single) {
        lifting = control::side_index(pipeline.plan()[phase.step - 1].side);
      }
      control::PipelineInput in;
      in.t = t_walk;
      in.xi_W = xi_W;
      for (int i = 0; i < 2; ++i) {
        const auto s = static_cast<std::size_t>(i);
        if (world.in_contact(i) || i == lifting) {
          in.p_W_sole[s] << world.foot(i).p_W, ground_z;
          in.yaw_sole[s] = world.foot(i).yaw;
        } else {  // the sole follows its reference but for the swing error
          in.swing_error_W = world.swing_error_W(i);
        }
      }
      const control::PipelineOutput& out = pipeline.update(in);
      for (int i = 0; i < 2; ++i) {
        if (world.in_contact(i) || i == lifting) continue;
        in.p_W_sole[static_cast<std::size_t>(i)] << out.swing.p_W.head<2>() + world.swing_error_W(i), out.swing.p_W.z();
        in.yaw_sole[static_cast<std::size_t>(i)] = out.swing.yaw;
      }
      last_phase = phase;
      if (lifting >= 0) world.lift_foot(lifting);

      // Seed paper eq. (10) at this tick; over the tick the VRP follows the
      // reference's own motion (its value one tick later), the feedback held.
      const Eigen::Vector3d v_W_cmd = dcm::dcm_tracking_vrp(out.reference, xi_W, config.gains.k_xi, b);
      const Eigen::Vector3d v_W_next = v_W_cmd + (pipeline.reference_at(t_walk + dt).v_W - out.reference.v_W);
      world.set_vrp_command(v_W_cmd, v_W_next);

      const Eigen::Vector2d dp =
          out.adjustment && out.adjustment->adjusted_footstep
              ? Eigen::Vector2d((out.adjustment->p_W_adjusted - out.adjustment->p_W_nominal).head<2>())
              : Eigen::Vector2d::Zero();
      meter.tick(t, xi_W, out.reference.xi_W, out.planned.xi_W, dp, out.touchdown, result);
      if (observer) {
        log.t = t_walk;
        log.phase = out.phase;
        log.p_W_com = world.p_W_com();
        log.xi_W = xi_W;
        log.xi_W_plan = out.planned.xi_W;
        log.xi_W_ref = out.reference.xi_W;
        log.v_W_ref = out.reference.v_W;
        log.v_W_cmd = v_W_cmd;
        log.p_W_sole = in.p_W_sole;
        log.dp = dp;
        log.cmp_saturated = world.vrp_saturated();
        state.t = t;
        foot_forces(world, state.feet);
        for (std::size_t i = 0; i < 2; ++i) log.f_W_foot[i] = state.feet[i].f_W;
        observer->on_tick(tick_record(t, log, state, timeline));
      }
      if (t >= judge.t) {
        const bool settled = meter.settled(t);
        result.outcome = settled ? Outcome::Recovered : Outcome::Fell;
        result.reason = settled ? judge.reason : "dcm_error";
        result.end_time = t;
        break;
      }
      world.step();
      if (const auto& fall = world.fall()) {
        record_fall(*fall, result);
        break;
      }
    }
  } catch (const std::exception& e) {
    result.outcome = Outcome::Error;
    result.reason = e.what();
    result.end_time = world.time();
  }
  meter.finish(result);
  result.swing_touchdown_error_x = swing_touchdown_error_x(spec, result);
  return result;
}

}  // namespace dcmstress::episode
