/// @file
/// `dcmstress run CAMPAIGN --out DIR`: a Monte Carlo campaign of episodes on
/// a pool of threads, or on the ranks of an MPI job (mpi_run.hpp), or one
/// shard of it, journalled as they finish, with the result tables and plots
/// in --out and the table printed at the end.

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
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
#include "mpi_run.hpp"
#include "signal_watcher.hpp"

namespace dcmstress::app {
namespace {

struct RunCommandOptions {
  std::string file, out;
  std::optional<unsigned> threads;
  std::optional<std::string> shard, shard_from_env;
  bool resume = false, force = false, quiet = false, mpi = false;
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

/// One run of a campaign into its output folder, in the steps the threaded
/// run and every rank of an MPI run share.
class CampaignRun final : public MpiRunSteps {
 public:
  CampaignRun(const RunCommandOptions& o, const campaign::Shard& shard, unsigned threads) : o_(o) {
    info_.command = o.command_line;
    info_.threads = threads;
    info_.shard = shard;
  }

  void load() override {
    spec_.emplace(campaign::load_campaign_spec(o_.file));
    robot_.emplace(campaign::load_robot_assets(spec_->base.robot));
    campaign::validate_cases(*spec_, *robot_, o_.file);
    if (o_.inject_failure && *o_.inject_failure >= campaign::episode_count(*spec_))
      throw InputError("--inject-failure: the campaign has " + std::to_string(campaign::episode_count(*spec_)) + " episodes");
  }
  const campaign::CampaignSpec& spec() const override { return *spec_; }
  const campaign::RobotAssets& robot() const override { return *robot_; }

  campaign::Journal& open_output(std::size_t ranks) override {
    campaign::prepare_output_folder(o_.out, *spec_, o_.file,
                                    o_.resume  ? campaign::ExistingResults::Resume
                                    : o_.force ? campaign::ExistingResults::Replace
                                               : campaign::ExistingResults::Refuse);
    journal_.emplace(std::filesystem::path(o_.out) / "journal.csv", *spec_);
    info_.ranks = ranks;
    info_.started = campaign::utc_now();
    campaign::write_manifest(o_.out, *spec_, info_);
    progress_.emplace(*spec_, o_.quiet);
    holds_output_ = true;
    return *journal_;
  }
  campaign::RunObserver& observer() override { return *progress_; }

  /// On a signal: says what happens, if this process holds the output (rank 0).
  void announce_stop() const {
    if (holds_output_)
      std::fputs("\ndcmstress run: stopping: no new episode starts, the running ones finish...\n", stderr);
  }

  /// The manifest, then the results and the table, or exit status 130 if episodes are missing.
  void finish(const campaign::RunReport& report, bool interrupted) {
    progress_.reset();
    info_.report = report;
    info_.interrupted = interrupted;
    info_.ended = campaign::utc_now();
    campaign::write_manifest(o_.out, *spec_, info_);
    if (!report.complete()) {
      throw ExitStatus(130, "interrupted with " + std::to_string(report.done) + " of " + std::to_string(report.total) +
                                " episodes in " + o_.out + "/journal.csv; run the same command with --resume to finish");
    }
    campaign::write_results(o_.out, *spec_, journal_->records());
    std::cout << campaign::results_markdown(*spec_, journal_->records()) << "Results in " << o_.out << " ("
              << report.total << " episodes, " << report.ran << " run now)\n";
  }

 private:
  const RunCommandOptions& o_;
  campaign::RunInfo info_;
  std::optional<campaign::CampaignSpec> spec_;
  std::optional<campaign::RobotAssets> robot_;
  std::optional<campaign::Journal> journal_;
  std::optional<CampaignProgress> progress_;
  std::atomic<bool> holds_output_{false};
};

void run(const RunCommandOptions& o) {
  if (o.threads && *o.threads < 1) throw InputError("-j: must be at least 1");
  if (o.resume && o.force) throw InputError("--resume, --force: give one of them");
  const campaign::Shard shard = shard_of(o);
  const MpiLaunch launch = detect_mpi_launch(o.mpi);
  const unsigned threads = o.threads.value_or(launch.active() ? 1u : std::max(1u, std::thread::hardware_concurrency()));
  CampaignRun campaign_run(o, shard, threads);

  if (launch.active()) {
    // Signals are blocked before MPI_Init, so that MPI's own threads do not take them.
    std::optional<campaign::RunReport> report;
    bool interrupted = false;
    {
      SignalWatcher signals([&campaign_run] { campaign_run.announce_stop(); });
      report = run_campaign_under_mpi(launch, campaign_run, shard, {threads, &signals.stop(), o.inject_failure});
      interrupted = signals.stop().load();
    }
    if (report) campaign_run.finish(*report, interrupted);
    return;
  }

  campaign_run.load();
  campaign::Journal& journal = campaign_run.open_output(1);
  campaign::RunReport report;
  bool interrupted = false;
  {
    SignalWatcher signals([&campaign_run] { campaign_run.announce_stop(); });
    campaign::RunOptions options;
    options.threads = threads;
    options.shard = shard;
    options.stop = &signals.stop();
    options.observer = &campaign_run.observer();
    options.inject_failure = o.inject_failure;
    report = campaign::run_campaign(campaign_run.robot(), campaign_run.spec(), journal, options);
    interrupted = signals.stop().load();
  }
  campaign_run.finish(report, interrupted);
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run a Monte Carlo campaign (schema: campaigns/campaign-example.toml): every case of perturbations under\n"
      "every strategy, on -j threads. Episodes are journalled in --out as they finish; at the end --out holds\n"
      "episodes.csv, recovery.csv, summary.json, report.md, manifest.json and SVG plots, and the recovery table\n"
      "is printed. Ctrl-C lets the running episodes finish and exits with status 130; --resume continues.\n"
      "Under MPI (OpenMPI's 'mpirun -n N dcmstress run ...', detected by OMPI_COMM_WORLD_SIZE > 1, or --mpi)\n"
      "rank 0 writes --out and hands out episodes one at a time to whichever rank is free; every rank, rank 0\n"
      "included, runs -j threads (default 1 under MPI). On Ctrl-C or SIGTERM mpirun signals the ranks a second\n"
      "later and kills them a second after that; 'kill -USR2 <mpirun pid>' reaches every rank at once and lets the\n"
      "running episodes finish (exit status 130). Finished episodes are in the journal either way.");
  cmd->add_option("campaign", o->file, "campaign file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "output folder")->required();
  cmd->add_option("-j,--jobs", o->threads, "threads (default: all cores; under MPI: 1 per rank)");
  cmd->add_option("--shard", o->shard, "run only shard K of N (K in 0..N-1): the episodes whose index is K mod N");
  cmd->add_option("--shard-from-env", o->shard_from_env,
                  "the shard from two environment variables VAR_K/VAR_N, e.g. SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT");
  cmd->add_flag("--resume", o->resume, "continue the results of this campaign in --out (after a kill or Ctrl-C)");
  cmd->add_flag("--force", o->force, "replace the campaign results in --out");
  cmd->add_flag("-q,--quiet", o->quiet, "no progress on stderr");
  cmd->add_flag("--mpi", o->mpi,
                "run as a rank of an MPI job also when OMPI_COMM_WORLD_SIZE does not say so (e.g. under srun)");
  cmd->add_option("--inject-failure", o->inject_failure, "test hook: episode INDEX throws instead of running")
      ->group("");
  cmd->callback([o] {
    o->command_line = "dcmstress run " + o->file + " --out " + o->out +
                      (o->threads ? " -j " + std::to_string(*o->threads) : "") + (o->mpi ? " --mpi" : "") +
                      (o->shard ? " --shard " + *o->shard : "") + (o->shard_from_env ? " --shard-from-env " + *o->shard_from_env : "") +
                      (o->resume ? " --resume" : "") + (o->force ? " --force" : "");
    run(*o);
  });
}

}  // namespace dcmstress::app
