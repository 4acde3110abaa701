#include "dcmstress/maxpush/max_push_command.hpp"

#include <cstdio>
#include <optional>

#include "dcmstress/campaign/campaign_output.hpp"
#include "dcmstress/episode/episode_toml.hpp"
#include "dcmstress/executor/manifest.hpp"
#include "dcmstress/executor/signal_watcher.hpp"
#include "dcmstress/exit_status.hpp"
#include "dcmstress/maxpush/curve_journal.hpp"
#include "dcmstress/maxpush/curve_output.hpp"
#include "dcmstress/maxpush/curve_progress.hpp"
#include "dcmstress/maxpush/curve_runner.hpp"
#include "dcmstress/maxpush/max_push_journal.hpp"
#include "dcmstress/maxpush/max_push_output.hpp"
#include "dcmstress/maxpush/max_push_progress.hpp"
#include "dcmstress/maxpush/max_push_runner.hpp"
#include "dcmstress/maxpush/max_push_toml.hpp"
#include "dcmstress/robot/robot_assets.hpp"
#include "dcmstress/sim/engine_kind.hpp"

namespace dcmstress::maxpush {
namespace {

/// What a run of either method did, and its tables when complete.
struct MethodRun {
  std::size_t total = 0, done = 0, episodes_run = 0;
  std::string markdown;
  std::string journal;  ///< its file name
};

MethodRun run_bisections(const MaxPushRequest& request, const MaxPushSpec& spec, const robot::RobotAssets& robot,
                         MaxPushJournal& journal, const std::atomic<bool>& stop) {
  MethodRun run{0, 0, 0, {}, "max_push_journal.csv"};
  MaxPushProgress progress(request.quiet);
  const MaxPushReport report =
      run_max_push(robot, spec, journal, {request.threads, &stop, &progress, request.shared_prefix});
  run.total = report.total, run.done = report.rows.size(), run.episodes_run = report.episodes_run;
  if (report.complete()) {
    write_max_push_results(request.out, spec, report.rows);
    run.markdown = max_push_markdown(spec, report.rows);
  }
  return run;
}

MethodRun run_curve_searches(const MaxPushRequest& request, const MaxPushSpec& spec, const robot::RobotAssets& robot,
                             CurveJournal& journal, const std::atomic<bool>& stop) {
  MethodRun run{0, 0, 0, {}, "curve_journal.csv"};
  CurveProgress progress(request.quiet);
  const CurveReport report =
      run_curves(robot, spec, journal, {request.threads, &stop, &progress, request.shared_prefix});
  run.total = report.total, run.done = report.rows.size(), run.episodes_run = report.episodes_run;
  if (report.complete()) {
    write_curve_results(request.out, spec, report.rows);
    run.markdown = curve_markdown(spec, report.rows);
  }
  return run;
}

}  // namespace

void max_push_command(const MaxPushRequest& request, std::ostream& out) {
  MaxPushSpec spec = load_max_push_spec(request.campaign_file);
  if (request.engine) spec.campaign.base.engine = episode::parse_engine(*request.engine, "--engine");
  if (request.controller)
    spec.campaign.base.controller = episode::parse_controller(*request.controller, "--controller");
  const robot::RobotAssets robot = robot::load_robot_assets(spec.campaign.base.robot);
  set_robot_scale(spec, robot);
  validate_max_push(spec, robot, request.campaign_file.string());

  campaign::require_resume_engine(request.out, spec.campaign.base.engine, request.existing);
  const io::OutputLock lock =
      executor::prepare_output_folder(request.out, resolved_max_push_json(spec), request.campaign_file,
                                      request.existing, campaign::result_files());
  // The journal of the spec's method, read (and checked) before anything is written.
  std::optional<MaxPushJournal> bisection_journal;
  std::optional<CurveJournal> curve_journal;
  if (spec.method == SearchMethod::Curve)
    curve_journal.emplace(request.out / "curve_journal.csv", search_count(spec), nuisance_names(spec));
  else bisection_journal.emplace(request.out / "max_push_journal.csv", search_count(spec));
  MaxPushRunInfo info;
  info.command = request.command_line;
  info.started = executor::utc_now();
  info.threads = request.threads;
  info.shared_prefix = request.shared_prefix && sim::simulates_whole_body(spec.campaign.base.engine);
  write_max_push_manifest(request.out, spec, info);

  MethodRun run;
  {
    executor::SignalWatcher signals([] {
      std::fputs("\ndcmstress max-push: stopping: no new episode starts, the running ones finish...\n", stderr);
    });
    run = curve_journal ? run_curve_searches(request, spec, robot, *curve_journal, signals.stop())
                        : run_bisections(request, spec, robot, *bisection_journal, signals.stop());
    info.interrupted = signals.stop().load();
  }
  info.ended = executor::utc_now();
  info.searches_done = run.done;
  info.episodes_run = run.episodes_run;
  write_max_push_manifest(request.out, spec, info);
  if (run.done < run.total) {
    throw ExitStatus(130, "interrupted with " + std::to_string(run.done) + " of " + std::to_string(run.total) +
                              " searches done, every finished episode in " + (request.out / run.journal).string() +
                              "; run the same command with --resume to finish");
  }
  out << run.markdown << "Results in " << request.out.string() << " (" << run.total << " searches, " << run.episodes_run
      << " episodes run now)\n";
}

}  // namespace dcmstress::maxpush
