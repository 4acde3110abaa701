#pragma once
/// @file
/// Runs the episodes of a campaign (or of one shard of it) that its journal
/// does not hold yet, on a pool of threads taking the next episode as they
/// free up (fallen episodes end early). Every episode is the real
/// run_episode; one that throws is recorded as outcome `error` with the
/// message as reason, and the campaign goes on. The parts (the pending
/// episodes, the journal as an EpisodeSink) serve other executors too (MPI).

#include <atomic>
#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/campaign/episode_pool.hpp"
#include "dcmstress/campaign/episode_record.hpp"
#include "dcmstress/campaign/journal.hpp"
#include "dcmstress/campaign/robot_assets.hpp"

namespace dcmstress::campaign {

/// Shard K of N (K in [0, N)): the episodes whose index is K modulo N.
struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
  bool contains(std::size_t episode) const { return episode % count == index; }
};

/// "K/N" with 0 <= K < N.
/// @throws dcmstress::InputError naming `where`.
Shard parse_shard(const std::string& text, const std::string& where);

/// Told of every finished episode (called under the journal's order, one at a time).
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_episode(const EpisodeRecord& record, std::size_t done, std::size_t total) = 0;
};

struct RunOptions {
  unsigned threads = 1;
  Shard shard;
  const std::atomic<bool>* stop = nullptr;  ///< when set, no new episode starts; running ones finish
  RunObserver* observer = nullptr;
  std::optional<std::size_t> inject_failure;  ///< test hook: this episode throws instead of running
};

struct RunReport {
  std::size_t total = 0;     ///< episodes of the shard
  std::size_t done = 0;      ///< in the journal now
  std::size_t ran = 0;       ///< by this call
  bool complete() const { return done == total; }
};

/// What a run of a shard has to do: its counts so far and the episodes the
/// journal lacks, in index order.
struct PendingEpisodes {
  RunReport report;                ///< total and done; ran = 0
  std::vector<std::size_t> todo;
};

/// The episodes of the shard that are not among the journal's records.
/// @throws dcmstress::InputError if the journal holds episodes outside the shard.
PendingEpisodes pending_episodes(const CampaignSpec& spec, const Journal& journal, const Shard& shard);

/// The journal as the sink of finished episodes: each is appended, counted
/// in the report and shown to the observer, one at a time (thread-safe).
class JournalSink final : public EpisodeSink {
 public:
  JournalSink(Journal& journal, RunReport report, RunObserver* observer)
      : journal_(journal), report_(report), observer_(observer) {}
  void finished(const EpisodeRecord& record) override;
  /// The counts so far (not thread-safe against finished()).
  const RunReport& report() const { return report_; }

 private:
  Journal& journal_;
  RunReport report_;
  RunObserver* observer_;
  std::mutex mutex_;
};

/// Runs what the journal lacks of the shard.
/// @throws dcmstress::InputError if the journal holds episodes outside the shard.
RunReport run_campaign(const RobotAssets& robot, const CampaignSpec& spec, Journal& journal, const RunOptions& options);

}  // namespace dcmstress::campaign
