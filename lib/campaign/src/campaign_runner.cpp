#include "dcmstress/campaign/campaign_runner.hpp"

#include <charconv>
#include <string_view>

#include "dcmstress/campaign/campaign_plan.hpp"
#include "dcmstress/input_error.hpp"

namespace dcmstress::campaign {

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

PendingEpisodes pending_episodes(const CampaignSpec& spec, const Journal& journal, const Shard& shard) {
  const std::size_t episodes = episode_count(spec);
  std::vector<bool> done(episodes, false);
  PendingEpisodes pending;
  for (const EpisodeRecord& r : journal.records()) {
    if (r.index >= episodes || !shard.contains(r.index))
      throw InputError("the journal holds episode " + std::to_string(r.index) + ", which is not of shard " +
                       std::to_string(shard.index) + "/" + std::to_string(shard.count));
    if (!done[r.index]) ++pending.report.done;
    done[r.index] = true;
  }
  for (std::size_t i = shard.index; i < episodes; i += shard.count) {
    ++pending.report.total;
    if (!done[i]) pending.todo.push_back(i);
  }
  return pending;
}

void JournalSink::finished(const EpisodeRecord& record) {
  const std::lock_guard lock(mutex_);
  journal_.append(record);
  ++report_.done;
  ++report_.ran;
  if (observer_) observer_->on_episode(record, report_.done, report_.total);
}

RunReport run_campaign(const RobotAssets& robot, const CampaignSpec& spec, Journal& journal, const RunOptions& options) {
  PendingEpisodes pending = pending_episodes(spec, journal, options.shard);
  EpisodeQueue queue(std::move(pending.todo));
  JournalSink sink(journal, pending.report, options.observer);
  run_episode_pool(robot, spec, queue, sink, {options.threads, options.stop, options.inject_failure});
  return sink.report();
}

}  // namespace dcmstress::campaign
