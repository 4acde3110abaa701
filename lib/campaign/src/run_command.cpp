#include "dcmstress/campaign/run_command.hpp"

#include <atomic>
#include <cstdio>
#include <memory>
#include <optional>

#include "dcmstress/campaign/campaign_output.hpp"
#include "dcmstress/campaign/campaign_plan.hpp"
#include "dcmstress/campaign/campaign_progress.hpp"
#include "dcmstress/campaign/campaign_runner.hpp"
#include "dcmstress/campaign/campaign_toml.hpp"
#include "dcmstress/campaign/episode_journal.hpp"
#include "dcmstress/campaign/recovery_table.hpp"
#include "dcmstress/campaign/shared_prefix.hpp"
#include "dcmstress/episode/episode_toml.hpp"
#include "dcmstress/executor/manifest.hpp"
#include "dcmstress/executor/signal_watcher.hpp"
#include "dcmstress/exit_status.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/robot/robot_assets.hpp"
#include "dcmstress/sim/engine_kind.hpp"

namespace dcmstress::campaign {
namespace {

/// One run of a campaign into its output folder, in the steps the threaded
/// run and every rank of an MPI run share.
class CampaignRun final : public executor::MpiRunSteps {
 public:
  explicit CampaignRun(const RunRequest& request) : request_(request) {
    info_.command = request.command_line;
    info_.threads = request.threads;
    info_.shard = request.shard;
  }

  void load() override {
    spec_.emplace(load_campaign_spec(request_.campaign_file));
    if (request_.engine) spec_->base.engine = episode::parse_engine(*request_.engine, "--engine");
    if (request_.controller) spec_->base.controller = episode::parse_controller(*request_.controller, "--controller");
    robot_.emplace(robot::load_robot_assets(spec_->base.robot));
    spec_->push_scale = push_scale(*robot_);
    info_.shared_prefix = request_.shared_prefix && sim::simulates_whole_body(spec_->base.engine);
    validate_cases(*spec_, *robot_, request_.campaign_file.string());
    if (request_.inject_failure && *request_.inject_failure >= episode_count(*spec_))
      throw InputError("--inject-failure: the campaign has " + std::to_string(episode_count(*spec_)) + " episodes");
  }

  /// Each thread's episodes branch from its own trunk when prefixes are shared, else each runs alone here.
  executor::RowTask thread_task() override {
    if (info_.shared_prefix) {
      auto runner = std::make_shared<SharedPrefixRunner>(*robot_, *spec_, request_.inject_failure);
      return [runner](std::size_t index) { return runner->run(index); };
    }
    return [this](std::size_t index) {
      return episodes_csv_row(*spec_, run_campaign_episode(*robot_, *spec_, index, request_.inject_failure));
    };
  }

  executor::PendingTasks open_output(std::size_t ranks) override {
    lock_.emplace(prepare_output_folder(request_.out, *spec_, request_.campaign_file, request_.existing));
    journal_.emplace(request_.out / "journal.csv", *spec_, request_.shard);
    info_.ranks = ranks;
    info_.started = executor::utc_now();
    write_manifest(request_.out, *spec_, info_);
    progress_.emplace(*spec_, request_.quiet);
    executor::PendingTasks pending = pending_episodes(*spec_, *journal_, request_.shard);
    if (info_.shared_prefix) pending.todo = order_by_prefix(*spec_, *robot_, std::move(pending.todo));
    sink_.emplace(*journal_, pending.report, &*progress_);
    holds_output_ = true;
    return pending;
  }

  executor::RowSink& sink() override { return *sink_; }

  /// On a signal: says what happens, if this process holds the output (rank 0).
  void announce_stop() const {
    if (holds_output_)
      std::fputs("\ndcmstress run: stopping: no new episode starts, the running ones finish...\n", stderr);
  }

  /// The manifest, then the results and the table, or exit status 130 if episodes are missing.
  void finish(bool interrupted, std::ostream& report) {
    const executor::RunReport counts = sink_->report();
    progress_.reset();
    info_.report = counts;
    info_.interrupted = interrupted;
    info_.ended = executor::utc_now();
    write_manifest(request_.out, *spec_, info_);
    if (!counts.complete()) {
      throw ExitStatus(130, "interrupted with " + std::to_string(counts.done) + " of " + std::to_string(counts.total) +
                                " episodes in " + (request_.out / "journal.csv").string() +
                                "; run the same command with --resume to finish");
    }
    const RecoveryTable table = write_results(request_.out, *spec_, {journal_->file()});
    report << recovery_markdown(*spec_, table) << "Results in " << request_.out.string() << " (" << counts.total
           << " episodes, " << counts.ran << " run now)\n";
  }

 private:
  const RunRequest& request_;
  std::optional<io::OutputLock> lock_;  ///< first: released last
  RunInfo info_;
  std::optional<CampaignSpec> spec_;
  std::optional<robot::RobotAssets> robot_;
  std::optional<EpisodeJournal> journal_;
  std::optional<CampaignProgress> progress_;
  std::optional<JournalSink> sink_;
  std::atomic<bool> holds_output_{false};
};

}  // namespace

void run_campaign_command(const RunRequest& request, std::ostream& report) {
  CampaignRun run(request);
  bool holds_output = false;
  bool interrupted = false;
  {
    // Under MPI, signals are blocked before MPI_Init, so that MPI's own threads do not take them.
    executor::SignalWatcher signals([&run] { run.announce_stop(); });
    const executor::PoolOptions pool{request.threads, &signals.stop()};
    if (request.mpi.active()) {
      holds_output = executor::run_under_mpi(request.mpi, run, pool);
    } else {
      run.load();
      executor::PendingTasks pending = run.open_output(1);
      executor::TaskQueue queue(std::move(pending.todo));
      executor::run_row_pool(
          queue, [&run] { return run.thread_task(); }, run.sink(), pool);
      holds_output = true;
    }
    interrupted = signals.stop().load();
  }
  if (holds_output) run.finish(interrupted, report);
}

}  // namespace dcmstress::campaign
