/// @file
/// `dcmstress run CAMPAIGN --out DIR`: a Monte Carlo campaign of episodes on
/// a pool of threads (or one shard of it), journalled as they finish, with
/// the result tables and plots in --out and the table printed at the end.

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include "campaign_progress.hpp"
#include "commands.hpp"
#include "dcmstress/campaign/campaign_output.hpp"
#include "dcmstress/campaign/campaign_plan.hpp"
#include "dcmstress/campaign/campaign_runner.hpp"
#include "dcmstress/campaign/campaign_toml.hpp"
#include "dcmstress/campaign/journal.hpp"
#include "dcmstress/campaign/robot_assets.hpp"
#include "dcmstress/input_error.hpp"
#include "signal_watcher.hpp"

namespace dcmstress::app {
namespace {

struct RunCommandOptions {
  std::string file, out;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::optional<std::string> shard, shard_from_env;
  bool resume = false, force = false, quiet = false;
  std::optional<std::size_t> inject_failure;
  std::string command_line;  ///< for the manifest
};

campaign::Shard shard_of(const RunCommandOptions& o) {
  if (o.shard && o.shard_from_env) throw InputError("--shard, --shard-from-env: give one of them");
  if (o.shard) return campaign::parse_shard(*o.shard, "--shard");
  if (!o.shard_from_env) return {};
  const std::string& vars = *o.shard_from_env;
  const std::size_t slash = vars.find('/');
  if (slash == std::string::npos) throw InputError("--shard-from-env: '" + vars + "' is not VAR_K/VAR_N");
  const auto value = [&](const std::string& name) {
    const char* v = std::getenv(name.c_str());
    if (!v) throw InputError("--shard-from-env: the environment variable " + name + " is not set");
    return std::string(v);
  };
  const std::string k = value(vars.substr(0, slash));
  return campaign::parse_shard(k + "/" + value(vars.substr(slash + 1)), "--shard-from-env " + vars);
}

void run(const RunCommandOptions& o) {
  if (o.threads < 1) throw InputError("-j: must be at least 1");
  if (o.resume && o.force) throw InputError("--resume, --force: give one of them");
  const campaign::Shard shard = shard_of(o);
  const campaign::CampaignSpec spec = campaign::load_campaign_spec(o.file);
  const campaign::RobotAssets robot = campaign::load_robot_assets(spec.base.robot);
  campaign::validate_cases(spec, robot, o.file);
  if (o.inject_failure && *o.inject_failure >= campaign::episode_count(spec))
    throw InputError("--inject-failure: the campaign has " + std::to_string(campaign::episode_count(spec)) + " episodes");

  campaign::prepare_output_folder(o.out, spec, o.file,
                                  o.resume  ? campaign::ExistingResults::Resume
                                  : o.force ? campaign::ExistingResults::Replace
                                            : campaign::ExistingResults::Refuse);
  campaign::Journal journal(std::filesystem::path(o.out) / "journal.csv", spec);
  campaign::RunInfo info;
  info.command = o.command_line;
  info.started = campaign::utc_now();
  info.threads = o.threads;
  info.shard = shard;
  campaign::write_manifest(o.out, spec, info);

  {
    SignalWatcher signals([] {
      std::fputs("\ndcmstress run: stopping: no new episode starts, the running ones finish...\n", stderr);
    });
    CampaignProgress progress(spec, o.quiet);
    campaign::RunOptions options;
    options.threads = o.threads;
    options.shard = shard;
    options.stop = &signals.stop();
    options.observer = &progress;
    options.inject_failure = o.inject_failure;
    info.report = campaign::run_campaign(robot, spec, journal, options);
    info.interrupted = signals.stop().load();
  }
  info.ended = campaign::utc_now();
  campaign::write_manifest(o.out, spec, info);
  if (!info.report.complete()) {
    throw ExitStatus(130, "interrupted with " + std::to_string(info.report.done) + " of " + std::to_string(info.report.total) +
                      " episodes in " + o.out + "/journal.csv; run the same command with --resume to finish");
  }
  campaign::write_results(o.out, spec, journal.records());
  std::cout << campaign::results_markdown(spec, journal.records()) << "Results in " << o.out << " (" << info.report.total
            << " episodes, " << info.report.ran << " run now)\n";
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run a Monte Carlo campaign (schema: campaigns/campaign-example.toml): every case of perturbations under\n"
      "every strategy, on -j threads. Episodes are journalled in --out as they finish; at the end --out holds\n"
      "episodes.csv, recovery.csv, summary.json, report.md, manifest.json and SVG plots, and the recovery table\n"
      "is printed. Ctrl-C lets the running episodes finish and exits with status 130; --resume continues.");
  cmd->add_option("campaign", o->file, "campaign file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "output folder")->required();
  cmd->add_option("-j,--jobs", o->threads, "threads (default: all cores)");
  cmd->add_option("--shard", o->shard, "run only shard K of N (K in 0..N-1): the episodes whose index is K mod N");
  cmd->add_option("--shard-from-env", o->shard_from_env,
                  "the shard from two environment variables VAR_K/VAR_N, e.g. SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT");
  cmd->add_flag("--resume", o->resume, "continue the results of this campaign in --out (after a kill or Ctrl-C)");
  cmd->add_flag("--force", o->force, "replace the campaign results in --out");
  cmd->add_flag("-q,--quiet", o->quiet, "no progress on stderr");
  cmd->add_option("--inject-failure", o->inject_failure, "test hook: episode INDEX throws instead of running")
      ->group("");
  cmd->callback([o] {
    o->command_line = "dcmstress run " + o->file + " --out " + o->out + " -j " + std::to_string(o->threads) +
                      (o->shard ? " --shard " + *o->shard : "") + (o->shard_from_env ? " --shard-from-env " + *o->shard_from_env : "") +
                      (o->resume ? " --resume" : "") + (o->force ? " --force" : "");
    run(*o);
  });
}

}  // namespace dcmstress::app
