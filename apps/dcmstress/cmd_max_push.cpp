/// @file
/// `dcmstress max-push CAMPAIGN --out DIR`: per strategy, direction and push
/// timing, the largest recoverable push impulse by bisection (the rule in
/// max_push_search.hpp), searches on a pool of threads, every episode
/// journalled; max_push.csv, the summary, report.md and the polar plot in
/// --out, the tables printed at the end.

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "commands.hpp"
#include "dcmstress/campaign/campaign_output.hpp"
#include "dcmstress/campaign/max_push_journal.hpp"
#include "dcmstress/campaign/max_push_output.hpp"
#include "dcmstress/campaign/max_push_runner.hpp"
#include "dcmstress/campaign/max_push_toml.hpp"
#include "dcmstress/campaign/robot_assets.hpp"
#include "dcmstress/input_error.hpp"
#include "max_push_progress.hpp"
#include "signal_watcher.hpp"

namespace dcmstress::app {
namespace {

struct MaxPushOptions {
  std::string file, out;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  bool resume = false, force = false, quiet = false;
  std::string command_line;  ///< for the manifest
};

void max_push(const MaxPushOptions& o) {
  if (o.threads < 1) throw InputError("-j: must be at least 1");
  if (o.resume && o.force) throw InputError("--resume, --force: give one of them");
  const campaign::MaxPushSpec spec = campaign::load_max_push_spec(o.file);
  const campaign::RobotAssets robot = campaign::load_robot_assets(spec.campaign.base.robot);
  campaign::validate_max_push(spec, robot, o.file);

  campaign::prepare_output_folder(o.out, campaign::resolved_max_push_json(spec), o.file,
                                  o.resume  ? campaign::ExistingResults::Resume
                                  : o.force ? campaign::ExistingResults::Replace
                                            : campaign::ExistingResults::Refuse);
  campaign::MaxPushJournal journal(std::filesystem::path(o.out) / "max_push_journal.csv", campaign::search_count(spec));
  campaign::MaxPushRunInfo info;
  info.command = o.command_line;
  info.started = campaign::utc_now();
  info.threads = o.threads;
  campaign::write_max_push_manifest(o.out, spec, info);

  campaign::MaxPushReport report;
  {
    SignalWatcher signals([] {
      std::fputs("\ndcmstress max-push: stopping: no new episode starts, the running ones finish...\n", stderr);
    });
    MaxPushProgress progress(o.quiet);
    campaign::MaxPushRunOptions options;
    options.threads = o.threads;
    options.stop = &signals.stop();
    options.observer = &progress;
    report = campaign::run_max_push(robot, spec, journal, options);
    info.interrupted = signals.stop().load();
  }
  info.ended = campaign::utc_now();
  info.searches_done = report.rows.size();
  info.episodes_run = report.episodes_run;
  campaign::write_max_push_manifest(o.out, spec, info);
  if (!report.complete()) {
    throw ExitStatus(130, "interrupted with " + std::to_string(report.rows.size()) + " of " + std::to_string(report.total) +
                              " searches done, every finished episode in " + o.out +
                              "/max_push_journal.csv; run the same command with --resume to finish");
  }
  campaign::write_max_push_results(o.out, spec, report.rows);
  std::cout << campaign::max_push_markdown(spec, report.rows) << "Results in " << o.out << " (" << report.total
            << " searches, " << report.episodes_run << " episodes run now)\n";
}

}  // namespace

void add_max_push_command(CLI::App& app) {
  auto o = std::make_shared<MaxPushOptions>();
  CLI::App* cmd = app.add_subcommand(
      "max-push",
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
  cmd->add_flag("--resume", o->resume, "continue the searches of this campaign in --out (after a kill or Ctrl-C)");
  cmd->add_flag("--force", o->force, "replace the results in --out");
  cmd->add_flag("-q,--quiet", o->quiet, "no progress on stderr");
  cmd->callback([o] {
    o->command_line = "dcmstress max-push " + o->file + " --out " + o->out + " -j " + std::to_string(o->threads) +
                      (o->resume ? " --resume" : "") + (o->force ? " --force" : "");
    max_push(*o);
  });
}

}  // namespace dcmstress::app
