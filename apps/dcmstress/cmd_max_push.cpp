/// @file
/// `dcmstress max-push CAMPAIGN --out DIR`: its flags mapped onto
/// maxpush::max_push_command (maxpush/max_push_command.hpp).

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "commands.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/maxpush/max_push_command.hpp"

namespace dcmstress::app {
namespace {

struct MaxPushOptions {
  std::string file, out;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  bool resume = false, force = false, quiet = false, no_shared_prefix = false;
  std::optional<std::string> engine, controller;
  std::string command_line;  ///< for the manifest
};

void max_push(const MaxPushOptions& o) {
  if (o.threads < 1) throw InputError("-j: must be at least 1");
  maxpush::MaxPushRequest request;
  request.existing = existing_results(o.resume, o.force);
  request.campaign_file = o.file;
  request.out = o.out;
  request.threads = o.threads;
  request.engine = o.engine;
  request.controller = o.controller;
  request.quiet = o.quiet;
  request.shared_prefix = !o.no_shared_prefix;
  request.command_line = o.command_line;
  maxpush::max_push_command(request, std::cout);
}

}  // namespace

void add_max_push_command(CLI::App& app) {
  auto o = std::make_shared<MaxPushOptions>();
  CLI::App* cmd = add_command(
      app, "max-push", "Find the largest recoverable push per strategy, direction and push timing (bisection)",
      "The largest recoverable push impulse per strategy, direction and push timing (the campaign's own and,\n"
      "with [max_push] ss_phases/ds_phases, a sample of gait phases), by bisection: min must recover (else\n"
      "'below', 0), max must fall (else 'above', censored at max), then halve [lo, hi] until hi - lo <= tolerance;\n"
      "lo is the largest recovered impulse found, hi the smallest falling one. Recovery need not be monotonic:\n"
      "this is one transition, not necessarily the highest. The campaign file is that of `run`\n"
      "(campaigns/campaign-example.toml) without push.impulse, with one push timing and a [max_push] table\n"
      "(min, max, tolerance N s; phase_steps, ss_phases, ds_phases; defaults 1, 65, 0.5, none). Searches run\n"
      "on -j threads, results do not depend on -j. --out then holds max_push.csv, max_push_summary.csv (min,\n"
      "median, max over the phases), report.md, max_push.svg (polar, 0 deg forward up, 90 deg left to the\n"
      "left), campaign.json, manifest.json and max_push_journal.csv (every episode). Ctrl-C lets the running\n"
      "episodes finish and exits with status 130; --resume replays the journal and runs only the rest.");
  cmd->add_option("campaign", o->file, "campaign file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "output folder")->required();
  cmd->add_option("-j,--jobs", o->threads, "threads (default: all cores)");
  cmd->add_option("--engine", o->engine, engine_help());
  cmd->add_option("--controller", o->controller,
                  "whole-body controller, replacing the file's `controller`: inverse-dynamics | qp (default: the "
                  "robot.toml's [controller] kind)");
  cmd->add_flag("--resume", o->resume, "continue the searches of this campaign in --out (after a kill or Ctrl-C)");
  cmd->add_flag("--force", o->force, "replace the results in --out");
  cmd->add_flag("-q,--quiet", o->quiet, "no progress on stderr");
  cmd->add_flag("--no-shared-prefix", o->no_shared_prefix,
                "simulate every trial from the start; by default the trials of a strategy simulate the walk\n"
                "before their push once per thread (the results are the same)");
  cmd->callback([o] {
    o->command_line = "dcmstress max-push " + o->file + " --out " + o->out + " -j " + std::to_string(o->threads) +
                      (o->engine ? " --engine " + *o->engine : "") +
                      (o->controller ? " --controller " + *o->controller : "") + (o->resume ? " --resume" : "") +
                      (o->force ? " --force" : "") + (o->no_shared_prefix ? " --no-shared-prefix" : "");
    max_push(*o);
  });
}

}  // namespace dcmstress::app
