#include "dcmstress/campaign/campaign_runner.hpp"

#include <charconv>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "dcmstress/campaign/campaign_plan.hpp"
#include "dcmstress/campaign/episode.hpp"
#include "dcmstress/input_error.hpp"

namespace dcmstress::campaign {
namespace {

EpisodeRecord run_one(const RobotAssets& robot, const CampaignSpec& spec, std::size_t index, const RunOptions& options) {
  const std::size_t strategy = index % spec.strategies.size();
  std::vector<double> values = case_values(spec, index / spec.strategies.size());
  try {
    if (options.inject_failure == index) throw std::runtime_error("injected failure (test hook)");
    const EpisodeResult result = run_episode(robot, episode_spec(spec, strategy, values));
    return make_record(index, strategy, std::move(values), result);
  } catch (const std::exception& e) {
    return error_record(index, strategy, std::move(values), e.what());
  }
}

}  // namespace

Shard parse_shard(const std::string& text, const std::string& where) {
  const std::size_t slash = text.find('/');
  Shard shard;
  const auto number = [&](std::string_view s, std::size_t& out) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && end == s.data() + s.size() && !s.empty();
  };
  if (slash == std::string::npos || !number(std::string_view(text).substr(0, slash), shard.index) ||
      !number(std::string_view(text).substr(slash + 1), shard.count) || shard.count == 0 || shard.index >= shard.count)
    throw InputError(where + ": '" + text + "' is not a shard (expected K/N with 0 <= K < N, e.g. 0/4)");
  return shard;
}

RunReport run_campaign(const RobotAssets& robot, const CampaignSpec& spec, Journal& journal, const RunOptions& options) {
  const std::size_t episodes = episode_count(spec);
  std::vector<bool> done(episodes, false);
  RunReport report;
  for (const EpisodeRecord& r : journal.records()) {
    if (r.index >= episodes || !options.shard.contains(r.index))
      throw InputError("the journal holds episode " + std::to_string(r.index) + ", which is not of shard " +
                       std::to_string(options.shard.index) + "/" + std::to_string(options.shard.count));
    if (!done[r.index]) ++report.done;
    done[r.index] = true;
  }
  std::vector<std::size_t> todo;
  for (std::size_t i = options.shard.index; i < episodes; i += options.shard.count) {
    ++report.total;
    if (!done[i]) todo.push_back(i);
  }

  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr failure;  // of the journal (a disk error): stops the run, rethrown below
  std::mutex report_mutex;
  const auto worker = [&] {
    for (;;) {
      if (failed || (options.stop && options.stop->load())) return;
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      const EpisodeRecord record = run_one(robot, spec, todo[k], options);
      const std::lock_guard lock(report_mutex);
      try {
        journal.append(record);
      } catch (...) {
        if (!failure) failure = std::current_exception();
        failed = true;
        return;
      }
      ++report.done;
      ++report.ran;
      if (options.observer) options.observer->on_episode(record, report.done, report.total);
    }
  };
  std::vector<std::jthread> pool;
  for (unsigned t = 1; t < std::max(1u, options.threads); ++t) pool.emplace_back(worker);
  worker();
  pool.clear();
  if (failure) std::rethrow_exception(failure);
  return report;
}

}  // namespace dcmstress::campaign
