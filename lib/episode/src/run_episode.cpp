#include "dcmstress/episode/run_episode.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include "body_meter.hpp"
#include "dcmstress/sim/simulator.hpp"
#include "episode_meter.hpp"
#include "episode_rules.hpp"
#include "run_reduced_episode.hpp"

namespace dcmstress::episode {

EpisodeResult run_episode(const robot::RobotAssets& robot, const EpisodeSpec& spec, EpisodeObserver* observer) {
  if (!sim::simulates_whole_body(spec.engine)) return run_reduced_episode(robot, spec, observer);
  const dcm::Timing timing = timing_of(robot, spec);
  dcm::validate(timing);
  const dcm::FootstepPlan plan = episode_plan(robot, spec);
  const EpisodeTimeline timeline = episode_timeline(spec, plan.size());

  sim::SimConfig sim_config = robot.config.sim;
  sim_config.engine = spec.engine;
  sim::Simulator sim(*robot.urdf, sim_config);
  sim.reset(robot.q_nominal, Eigen::VectorXd::Zero(robot.model.nv()));

  double last_perturbation_end = -1.0;
  if (spec.push) {
    check_perturbation(spec.push->force, "push");
    const auto [t0, t1] = *timeline.push;
    sim.add_link_force(sim::LinkForce::from_impulse(spec.push->link, spec.push->force.point,
                                                    impulse_W(spec.push->force, plan, timing, t0 - spec.stand_time), t0,
                                                    spec.push->force.duration));
    last_perturbation_end = t1;
  }
  if (spec.swing_disturbance) {
    const SwingDisturbance& d = *spec.swing_disturbance;
    check_perturbation(d.force, "swing_disturbance");
    const auto [t0, t1] = *timeline.disturbance;
    const bool left = plan[d.force.at.step + 1].side == dcm::Side::Left;
    const robot::FootConfig& foot = left ? robot.config.feet.left : robot.config.feet.right;
    sim.add_link_force(sim::LinkForce::from_impulse(foot.link, d.at_sole ? foot.sole_offset : d.force.point,
                                                    impulse_W(d.force, plan, timing, t0 - spec.stand_time), t0,
                                                    d.force.duration));
    last_perturbation_end = std::max(last_perturbation_end, t1);
  }

  control::ControllerConfig config = robot::controller_config(robot.config, spec.t_ss, spec.t_ds, spec.strategy);
  config.swing.apex_height = spec.swing_apex;
  control::WalkingController controller(robot.model, config, plan, robot.q_nominal);

  const Judgement judge = judgement(spec, timeline, last_perturbation_end);
  EpisodeMeter meter(spec, timeline);
  BodyMeter body(robot);

  if (observer) observer->on_start(timeline);
  EpisodeResult result;
  try {
    for (;;) {
      const sim::RobotState state = sim.sense();
      const double t = state.t;
      const Eigen::VectorXd& tau =
          controller.tick(t - spec.stand_time, state.q, state.v, {state.feet[0].f_W.z(), state.feet[1].f_W.z()});
      const control::TickLog& log = controller.log();
      if (!tau.allFinite() || !state.q.allFinite() || !state.v.allFinite()) {
        result.outcome = Outcome::Error;
        result.reason = "non-finite state or torques";
        result.end_time = t;
        break;
      }
      meter.tick(t, log.xi_W, log.xi_W_ref, log.xi_W_plan, log.dp, controller.pipeline_output().touchdown, result);
      if (observer) {
        TickRecord record;
        record.t = t;
        record.control = &log;
        record.state = &state;
        record.push_active = timeline.push && t >= timeline.push->first && t < timeline.push->second;
        record.disturbance_active =
            timeline.disturbance && t >= timeline.disturbance->first && t < timeline.disturbance->second;
        observer->on_tick(record);
      }
      if (t >= judge.t) {
        const bool settled = meter.settled(t);
        result.outcome = settled ? Outcome::Recovered : Outcome::Fell;
        result.reason = settled ? judge.reason : "dcm_error";
        result.end_time = t;
        break;
      }
      body.tick(log, state, tau, sim_config.dt);
      sim.set_joint_torques(tau);
      sim.step();
      if (const auto& fall = sim.fall()) {
        record_fall(*fall, result);
        break;
      }
    }
  } catch (const std::exception& e) {
    result.outcome = Outcome::Error;
    result.reason = e.what();
    result.end_time = sim.time();
  }
  meter.finish(result);
  body.finish(result);
  result.swing_touchdown_error_x = swing_touchdown_error_x(spec, result);
  return result;
}

}  // namespace dcmstress::episode
