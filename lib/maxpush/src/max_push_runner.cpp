#include "dcmstress/maxpush/max_push_runner.hpp"

#include <algorithm>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "dcmstress/executor/task_pool.hpp"
#include "dcmstress/io/csv_fields.hpp"
#include "dcmstress/maxpush/trial_runner.hpp"

namespace dcmstress::maxpush {
namespace {

using TrialKey = std::pair<std::size_t, double>;  // search, impulse

/// "index impulse", a trial's request (the impulse in round-trip text).
std::string trial_request(std::size_t index, double impulse) {
  return std::to_string(index) + " " + io::round_trip_text(impulse);
}

/// The episode of a trial's request.
episode::EpisodeSpec trial_episode(const MaxPushSpec& spec, std::string_view request) {
  const std::size_t space = request.find(' ');
  const std::size_t index = std::stoul(std::string(request.substr(0, space)));
  return search_episode(spec, search_point(spec, index), std::stod(std::string(request.substr(space + 1))));
}

}  // namespace

MaxPushReport run_max_push(const robot::RobotAssets& robot, const MaxPushSpec& spec, MaxPushJournal& journal,
                           const MaxPushRunOptions& options) {
  std::map<TrialKey, episode::Outcome> journalled;
  for (const TrialRecord& r : journal.previous()) journalled.emplace(TrialKey{r.search, r.impulse}, r.outcome);

  MaxPushReport report;
  report.total = search_count(spec);
  std::atomic<bool> failed{false};
  std::exception_ptr failure;  // of the journal (a disk error): stops the run, rethrown below
  std::mutex mutex;            // guards report and failure
  const auto stopping = [&] { return failed.load() || (options.stop && options.stop->load()); };

  const auto search = [&](std::size_t index, TrialRunner& trials) {
    if (failed) return;
    const long shared_steps = options.shared_prefix ? search_shared_steps(spec, robot, index) : 0;
    SearchRow row{index, search_point(spec, index), {}, 0};
    std::size_t ran = 0;
    const ImpulseTrial trial = [&](double impulse) -> std::optional<bool> {
      episode::Outcome outcome;
      if (const auto it = journalled.find(TrialKey{index, impulse}); it != journalled.end()) {
        outcome = it->second;
      } else {
        if (stopping()) return std::nullopt;
        const TrialOutcome ended = trials.run(trial_request(index, impulse), shared_steps);
        const TrialRecord record{index, impulse, ended.outcome, ended.reason};
        try {
          journal.append(record);
        } catch (...) {
          const std::lock_guard lock(mutex);
          if (!failure) failure = std::current_exception();
          failed = true;
          return std::nullopt;
        }
        outcome = record.outcome;
        ++ran;
      }
      row.errors += outcome == episode::Outcome::Error;
      return outcome == episode::Outcome::Recovered;
    };
    const std::optional<SearchResult> result = search_max_push(spec.range, trial);
    const std::lock_guard lock(mutex);
    report.episodes_run += ran;
    if (!result) return;
    row.result = *result;
    report.rows.push_back(row);
    if (options.observer) options.observer->on_result(row, report.rows.size(), report.total);
  };
  executor::TaskQueue queue(searches_by_prefix(spec, robot));
  const executor::TaskFactory thread_task = [&]() -> executor::Task {
    auto trials = std::make_shared<TrialRunner>(robot, options.shared_prefix, [&spec](std::string_view request) {
      return trial_episode(spec, request);
    });
    return [&search, trials](std::size_t index) { search(index, *trials); };
  };
  executor::run_task_pool(queue, thread_task, {options.threads, options.stop});
  if (failure) std::rethrow_exception(failure);
  std::sort(report.rows.begin(), report.rows.end(),
            [](const SearchRow& a, const SearchRow& b) { return a.index < b.index; });
  return report;
}

}  // namespace dcmstress::maxpush
