#pragma once
/// @file
/// The parts of a campaign run that the executor's pools (threads, MPI
/// ranks) run: the episodes a shard's journal lacks, one episode by index
/// (the real run_episode; one that throws is recorded as outcome `error`
/// with the message as reason, and the campaign goes on), and the journal as
/// the sink of their rows.

#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/campaign/episode_journal.hpp"
#include "dcmstress/campaign/episode_record.hpp"
#include "dcmstress/executor/observer.hpp"
#include "dcmstress/executor/shard.hpp"
#include "dcmstress/executor/task_pool.hpp"
#include "dcmstress/robot/robot_assets.hpp"

namespace dcmstress::campaign {

/// Told of every finished episode (called under the journal's order, one at a time).
using RunObserver = executor::Observer<EpisodeRecord>;

/// Runs one episode of the campaign by index: the real run_episode, or, if
/// it throws, a record of outcome `error` with the message as reason.
EpisodeRecord run_campaign_episode(const robot::RobotAssets& robot, const CampaignSpec& spec, std::size_t index,
                                   const std::optional<std::size_t>& inject_failure);

/// Runs an episode from its spec (run_episode, or the branch of a shared prefix).
using EpisodeRunner = std::function<episode::EpisodeResult(const episode::EpisodeSpec&)>;

/// The record of episode `index` run by `run`, as run_campaign_episode() makes it.
EpisodeRecord campaign_record(const CampaignSpec& spec, std::size_t index,
                              const std::optional<std::size_t>& inject_failure, const EpisodeRunner& run);

/// The episodes of the shard that the journal does not hold (it was opened
/// for the shard, so it holds none of another).
executor::PendingTasks pending_episodes(const CampaignSpec& spec, const EpisodeJournal& journal,
                                        const executor::Shard& shard);

/// The journal as the sink of finished episodes' rows: each is appended,
/// counted in the report and shown to the observer, one at a time
/// (thread-safe); nothing of it is kept.
class JournalSink final : public executor::RowSink {
 public:
  JournalSink(EpisodeJournal& journal, executor::RunReport report, RunObserver* observer)
      : journal_(journal), report_(report), observer_(observer) {}
  void finished(std::string row) override;
  /// The counts so far (not thread-safe against finished()).
  const executor::RunReport& report() const { return report_; }

 private:
  EpisodeJournal& journal_;
  executor::RunReport report_;
  RunObserver* observer_;
  std::mutex mutex_;
};

}  // namespace dcmstress::campaign
