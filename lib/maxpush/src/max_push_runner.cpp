#include "dcmstress/maxpush/max_push_runner.hpp"

#include <algorithm>
#include <exception>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <utility>

#include "dcmstress/episode/run_episode.hpp"
#include "dcmstress/executor/task_pool.hpp"

namespace dcmstress::maxpush {
namespace {

using TrialKey = std::pair<std::size_t, double>;  // search, impulse

TrialRecord run_trial(const robot::RobotAssets& robot, const MaxPushSpec& spec, std::size_t index, double impulse) {
  TrialRecord record{index, impulse, episode::Outcome::Error, {}};
  try {
    const episode::EpisodeResult result =
        episode::run_episode(robot, search_episode(spec, search_point(spec, index), impulse));
    record.outcome = result.outcome;
    record.reason = result.reason;
  } catch (const std::exception& e) {
    record.reason = e.what();
  }
  return record;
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

  const executor::Task search = [&](std::size_t index) {
    if (failed) return;
    SearchRow row{index, search_point(spec, index), {}, 0};
    std::size_t ran = 0;
    const ImpulseTrial trial = [&](double impulse) -> std::optional<bool> {
      episode::Outcome outcome;
      if (const auto it = journalled.find(TrialKey{index, impulse}); it != journalled.end()) {
        outcome = it->second;
      } else {
        if (stopping()) return std::nullopt;
        const TrialRecord record = run_trial(robot, spec, index, impulse);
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
  std::vector<std::size_t> all(report.total);
  std::iota(all.begin(), all.end(), std::size_t{0});
  executor::TaskQueue queue(std::move(all));
  executor::run_task_pool(queue, search, {options.threads, options.stop});
  if (failure) std::rethrow_exception(failure);
  std::sort(report.rows.begin(), report.rows.end(),
            [](const SearchRow& a, const SearchRow& b) { return a.index < b.index; });
  return report;
}

}  // namespace dcmstress::maxpush
