#include "dcmstress/campaign/max_push_runner.hpp"

#include <algorithm>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "dcmstress/campaign/episode.hpp"

namespace dcmstress::campaign {
namespace {

using TrialKey = std::pair<std::size_t, double>;  // search, impulse

TrialRecord run_trial(const RobotAssets& robot, const MaxPushSpec& spec, std::size_t index, double impulse) {
  TrialRecord record{index, impulse, Outcome::Error, {}};
  try {
    const EpisodeResult result = run_episode(robot, search_episode(spec, search_point(spec, index), impulse));
    record.outcome = result.outcome;
    record.reason = result.reason;
  } catch (const std::exception& e) {
    record.reason = e.what();
  }
  return record;
}

}  // namespace

MaxPushReport run_max_push(const RobotAssets& robot, const MaxPushSpec& spec, MaxPushJournal& journal,
                           const MaxPushRunOptions& options) {
  std::map<TrialKey, Outcome> journalled;
  for (const TrialRecord& r : journal.previous()) journalled.emplace(TrialKey{r.search, r.impulse}, r.outcome);

  MaxPushReport report;
  report.total = search_count(spec);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr failure;  // of the journal (a disk error): stops the run, rethrown below
  std::mutex mutex;            // guards report and failure
  const auto stopping = [&] { return failed.load() || (options.stop && options.stop->load()); };

  const auto worker = [&] {
    for (;;) {
      if (stopping()) return;
      const std::size_t index = next.fetch_add(1);
      if (index >= report.total) return;
      SearchRow row{index, search_point(spec, index), {}, 0};
      std::size_t ran = 0;
      const ImpulseTrial trial = [&](double impulse) -> std::optional<bool> {
        Outcome outcome;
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
        row.errors += outcome == Outcome::Error;
        return outcome == Outcome::Recovered;
      };
      const std::optional<SearchResult> result = search_max_push(spec.range, trial);
      const std::lock_guard lock(mutex);
      report.episodes_run += ran;
      if (!result) continue;
      row.result = *result;
      report.rows.push_back(row);
      if (options.observer) options.observer->on_search(row, report.rows.size(), report.total);
    }
  };
  {
    std::vector<std::jthread> pool;
    for (unsigned t = 1; t < std::max(1u, options.threads); ++t) pool.emplace_back(worker);
    worker();
  }
  if (failure) std::rethrow_exception(failure);
  std::sort(report.rows.begin(), report.rows.end(), [](const SearchRow& a, const SearchRow& b) { return a.index < b.index; });
  return report;
}

}  // namespace dcmstress::campaign
