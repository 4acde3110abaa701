/// @file
/// `dcmstress episode`: one episode of TORO (or another robot folder) on an
/// engine, from an episode file and/or flags, with its outputs in --out.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "commands.hpp"
#include "dcmstress/episode/engine_support.hpp"
#include "dcmstress/episode/episode_command.hpp"
#include "dcmstress/episode/episode_toml.hpp"
#include "dcmstress/input_error.hpp"

namespace dcmstress::app {
namespace {

/// A perturbation given on the command line; unset fields keep the file's values.
struct PerturbationFlags {
  std::optional<double> direction_deg, impulse, force, duration, offset;
  std::optional<std::size_t> step;
  std::optional<std::string> phase;
  bool any() const { return direction_deg || impulse || force || duration || offset || step || phase; }
};

struct EpisodeOptions {
  std::string file;
  std::string out;
  std::optional<std::string> robot, engine, controller, strategy;
  bool no_stumble = false;
  std::optional<int> steps;
  std::optional<double> step_length, step_lateral, step_width, turn_deg, t_ss, t_ds, stand_time, settle_time;
  bool early_judgement = false, quiet = false;
  std::optional<std::string> push_link;
  PerturbationFlags push, swing;
};

void add_perturbation_flags(CLI::App* cmd, const std::string& prefix, PerturbationFlags& f, const std::string& what) {
  cmd->add_option("--" + prefix + "-dir", f.direction_deg,
                  what + " direction, deg in the heading frame (0 forward, 90 left, 180 backward, 270 right)");
  cmd->add_option("--" + prefix + "-impulse", f.impulse, what + " impulse, N s (or give --" + prefix + "-force)");
  cmd->add_option("--" + prefix + "-force", f.force, what + " force, N (impulse = force x duration)");
  cmd->add_option("--" + prefix + "-duration", f.duration, what + " duration, s (default 0.1)");
  cmd->add_option("--" + prefix + "-step", f.step, what + " timing: step index (step i = SS on footstep i, then DS)");
  if (prefix == "push")
    cmd->add_option("--push-phase", f.phase, "push timing: phase of the step, SS or DS (default SS)");
  cmd->add_option("--" + prefix + "-offset", f.offset, what + " timing: s into the phase (default 0.05)");
}

void apply(const PerturbationFlags& f, episode::Perturbation& p, const char* flag_prefix) {
  if (f.direction_deg) p.direction_deg = *f.direction_deg;
  if (f.duration) p.duration = *f.duration;
  if (f.impulse && f.force)
    throw InputError(std::string("--") + flag_prefix + "-impulse and --" + flag_prefix + "-force: give one of them");
  if (f.impulse) p.impulse = *f.impulse;
  if (f.force) p.impulse = *f.force * p.duration;
  if (f.step) p.at.step = *f.step;
  if (f.offset) p.at.offset = *f.offset;
  if (f.phase) p.at.support = episode::parse_support(*f.phase, "--push-phase");
}

episode::EpisodeSpec build_spec(const EpisodeOptions& o) {
  episode::EpisodeSpec spec = o.file.empty() ? episode::EpisodeSpec{} : episode::load_episode_spec(o.file);
  if (o.robot) spec.robot = *o.robot;
  if (o.engine) spec.engine = episode::parse_engine(*o.engine, "--engine");
  if (o.strategy) {
    const auto stepping = control::stepping_from_name(*o.strategy);
    if (!stepping)
      throw InputError("--strategy: '" + *o.strategy +
                       "' is not a strategy (allowed: ankle, ankle+stepping, ankle+stepping-ss)");
    spec.strategy.stepping = *stepping;
  }
  if (o.controller) spec.controller = episode::parse_controller(*o.controller, "--controller");
  if (o.no_stumble) spec.strategy.stumble_recovery = false;
  if (o.steps) spec.gait.steps = *o.steps;
  if (o.step_length) spec.gait.step_length = *o.step_length;
  if (o.step_lateral) spec.gait.step_lateral = *o.step_lateral;
  if (o.step_width) spec.step_width = *o.step_width;
  if (o.turn_deg) spec.gait.turn = *o.turn_deg * M_PI / 180.0;
  if (o.t_ss) spec.t_ss = *o.t_ss;
  if (o.t_ds) spec.t_ds = *o.t_ds;
  if (o.stand_time) spec.stand_time = *o.stand_time;
  if (o.settle_time) spec.termination.settle_time = *o.settle_time;
  if (o.early_judgement) spec.termination.walk_to_end = false;
  if (o.push.any() || o.push_link) {
    if (!spec.push) spec.push = episode::Push{};
    if (o.push_link) spec.push->link = *o.push_link;
    apply(o.push, spec.push->force, "push");
  }
  if (o.swing.any()) {
    if (!spec.swing_disturbance) spec.swing_disturbance = episode::SwingDisturbance{};
    apply(o.swing, spec.swing_disturbance->force, "swing");
  }
  if (spec.gait.steps < 1) throw InputError("--steps: must be at least 1");
  if (!(spec.t_ss > 0.0) || !(spec.t_ds > 0.0)) throw InputError("--t-ss, --t-ds: must be > 0 s");
  episode::check_engine_support(spec, o.file.empty() ? std::string("the episode") : o.file);
  return spec;
}

void run(const EpisodeOptions& options) {
  episode::episode_command(build_spec(options), options.file, options.out, options.quiet, std::cout);
}

}  // namespace

void add_episode_command(CLI::App& app) {
  auto options = std::make_shared<EpisodeOptions>();
  CLI::App* cmd = add_command(
      app, "episode", "Run one episode and write its time series, summary and DCM figure",
      "Run one episode (in Bullet unless --engine or the file's `engine` says otherwise): the robot stands, walks the gait under the strategy, optionally pushed and/or\n"
      "disturbed on the swing foot. Writes timeseries.csv, summary.json and dcm.svg into --out.\n"
      "Flags override the values of the episode file (see campaigns/episode-example.toml for its schema).");
  cmd->add_option("file", options->file, "episode file (TOML); optional")->check(CLI::ExistingFile);
  cmd->add_option("--out", options->out, "output folder (created if needed)")->required();
  cmd->add_option("--robot", options->robot, "robot folder (default robots/toro)");
  cmd->add_option("--engine", options->engine, engine_help());
  cmd->add_option("--strategy", options->strategy,
                  "ankle | ankle+stepping | ankle+stepping-ss (default ankle+stepping)");
  cmd->add_option("--controller", options->controller,
                  "whole-body controller: inverse-dynamics | qp (default: the robot.toml's [controller] kind, "
                  "else inverse-dynamics)");
  cmd->add_flag("--no-stumble", options->no_stumble, "turn stumble recovery (VRP adaptation, section V) off");
  cmd->add_option("--steps", options->steps, "advancing steps before the closing step (default 10)");
  cmd->add_option("--step-length", options->step_length, "m per step along the heading (< 0: backward; default 0.15)");
  cmd->add_option("--step-lateral", options->step_lateral, "m sideways per leading-foot step (> 0: left; default 0)");
  cmd->add_option("--step-width", options->step_width, "m between the foot centres (default: the robot's stance)");
  cmd->add_option("--turn-deg", options->turn_deg, "deg of heading change per step (> 0: left; default 0)");
  cmd->add_option("--t-ss", options->t_ss, "s, single support (default 0.5)");
  cmd->add_option("--t-ds", options->t_ds, "s, double support (default 0.1)");
  cmd->add_option("--stand-time", options->stand_time, "s standing before the walk (default 1.5)");
  cmd->add_option("--settle-time", options->settle_time,
                  "s after the walk (or the last perturbation) to judge the outcome (default 1)");
  cmd->add_flag("--early-judgement", options->early_judgement,
                "judge settle-time after the last perturbation instead of after the whole walk");
  cmd->add_option("--push-link", options->push_link, "link pushed (default torso)");
  add_perturbation_flags(cmd, "push", options->push, "push");
  add_perturbation_flags(cmd, "swing", options->swing, "swing-foot disturbance (in a single support)");
  cmd->add_flag("-q,--quiet", options->quiet, "no progress on stderr");
  cmd->callback([options] { run(*options); });
}

}  // namespace dcmstress::app
