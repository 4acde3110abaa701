#include "dcmstress/maxpush/curve_runner.hpp"

#include <algorithm>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "dcmstress/campaign/counter_random.hpp"
#include "dcmstress/executor/task_pool.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/io/csv_fields.hpp"
#include "dcmstress/maxpush/trial_runner.hpp"

namespace dcmstress::maxpush {
namespace {

using TrialKey = std::pair<std::size_t, std::size_t>;  // search, trial

/// "index trial impulse", a trial's request (the impulse in round-trip text).
std::string trial_request(std::size_t index, std::size_t trial, double impulse) {
  return std::to_string(index) + " " + std::to_string(trial) + " " + io::round_trip_text(impulse);
}

/// The episode of a trial's request.
episode::EpisodeSpec trial_episode(const MaxPushSpec& spec, std::string_view request) {
  const std::size_t first = request.find(' '), second = request.find(' ', first + 1);
  return curve_episode(spec, std::stoul(std::string(request.substr(0, first))),
                       std::stod(std::string(request.substr(second + 1))),
                       std::stoul(std::string(request.substr(first + 1, second - first - 1))));
}

CurveRecord run_trial(const MaxPushSpec& spec, TrialRunner& trials, long shared_steps, std::size_t index,
                      double impulse, std::size_t trial) {
  const TrialOutcome ended = trials.run(trial_request(index, trial, impulse), shared_steps);
  return {index,
          trial,
          impulse,
          jittered_offset(spec, index, trial),
          ended.outcome,
          ended.reason,
          nuisance_values(spec, index, trial)};
}

/// Why a journalled trial is not this campaign's; empty if it is.
std::string foreign_trial(const MaxPushSpec& spec, const CurveRecord& r, double impulse) {
  const std::string trial = "search " + std::to_string(r.search) + " trial " + std::to_string(r.trial) + " was run ";
  if (r.impulse != impulse)
    return trial + "at " + io::round_trip_text(r.impulse) + " N s, this campaign's design asks for " +
           io::round_trip_text(impulse) + " N s";
  const auto drawn = [&](const std::string& what, double journalled, double value, const std::string& unit) {
    return trial + "with " + what + io::round_trip_text(journalled) + unit + ", this campaign draws " +
           io::round_trip_text(value) + unit;
  };
  if (const double offset = jittered_offset(spec, r.search, r.trial); r.offset != offset)
    return drawn("the push offset ", r.offset, offset, " s");
  const std::vector<double> values = nuisance_values(spec, r.search, r.trial);
  for (std::size_t k = 0; k < values.size(); ++k)
    if (r.nuisance.at(k) != values[k])
      return drawn(spec.nuisances[k].name + " = ", r.nuisance[k], values[k], " " + spec.nuisances[k].unit);
  return {};
}

}  // namespace

double jittered_offset(const MaxPushSpec& spec, std::size_t index, std::size_t trial) {
  campaign::CounterRandom random(spec.campaign.seed, index);
  double u = 0.0;
  for (std::size_t k = 0; k <= trial; ++k) u = random.uniform();
  const double offset = spec.timings.at(search_point(spec, index).timing).at.offset;
  return offset + spec.curve.offset_jitter * (2.0 * u - 1.0);
}

std::vector<double> nuisance_values(const MaxPushSpec& spec, std::size_t index, std::size_t trial) {
  std::vector<double> values;
  for (const Nuisance& n : spec.nuisances) values.push_back(draw_nuisance(n, spec.campaign.seed, index, trial));
  return values;
}

std::vector<std::string> nuisance_names(const MaxPushSpec& spec) {
  std::vector<std::string> names;
  for (const Nuisance& n : spec.nuisances) names.push_back(n.name);
  return names;
}

episode::EpisodeSpec curve_episode(const MaxPushSpec& spec, std::size_t index, double impulse, std::size_t trial) {
  episode::EpisodeSpec episode = search_episode(spec, search_point(spec, index), impulse);
  episode.push->force.at.offset = jittered_offset(spec, index, trial);
  const std::vector<double> values = nuisance_values(spec, index, trial);
  for (std::size_t k = 0; k < values.size(); ++k) apply_nuisance(episode, spec.nuisances[k], values[k]);
  return episode;
}

CurveReport run_curves(const robot::RobotAssets& robot, const MaxPushSpec& spec, CurveJournal& journal,
                       const CurveRunOptions& options) {
  std::map<TrialKey, CurveRecord> journalled;
  for (const CurveRecord& r : journal.previous()) journalled.emplace(TrialKey{r.search, r.trial}, r);

  CurveReport report;
  report.total = search_count(spec);
  std::atomic<bool> failed{false};
  std::exception_ptr failure;  // of the journal (a disk error, a foreign row): stops the run, rethrown below
  std::mutex mutex;            // guards report and failure
  const auto stopping = [&] { return failed.load() || (options.stop && options.stop->load()); };
  const auto fail = [&](std::exception_ptr e) {
    const std::lock_guard lock(mutex);
    if (!failure) failure = std::move(e);
    failed = true;
  };

  const auto search = [&](std::size_t index, TrialRunner& trials) {
    if (failed) return;
    const long shared_steps = options.shared_prefix ? search_shared_steps(spec, robot, index) : 0;
    CurveRow row{index, search_point(spec, index), {}, 0};
    std::size_t ran = 0;
    const CurveTrialFn trial = [&](double impulse, std::size_t number) -> std::optional<bool> {
      episode::Outcome outcome;
      if (const auto it = journalled.find(TrialKey{index, number}); it != journalled.end()) {
        if (const std::string why = foreign_trial(spec, it->second, impulse); !why.empty()) {
          fail(std::make_exception_ptr(InputError("curve_journal.csv: " + why + ": not this campaign's journal")));
          return std::nullopt;
        }
        outcome = it->second.outcome;
      } else {
        if (stopping()) return std::nullopt;
        const CurveRecord record = run_trial(spec, trials, shared_steps, index, impulse, number);
        try {
          journal.append(record);
        } catch (...) {
          fail(std::current_exception());
          return std::nullopt;
        }
        outcome = record.outcome;
        ++ran;
      }
      row.errors += outcome == episode::Outcome::Error;
      return outcome == episode::Outcome::Recovered;
    };
    std::optional<CurveResult> result = search_curve(spec.range, spec.curve, trial);
    const std::lock_guard lock(mutex);
    report.episodes_run += ran;
    if (!result) return;
    row.result = std::move(*result);
    report.rows.push_back(row);
    if (options.observer) options.observer->on_result(report.rows.back(), report.rows.size(), report.total);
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
            [](const CurveRow& a, const CurveRow& b) { return a.index < b.index; });
  return report;
}

}  // namespace dcmstress::maxpush
