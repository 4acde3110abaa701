#pragma once
/// @file
/// A pool of threads running the episodes of a campaign: each thread, as it
/// frees up, takes the next episode index from an EpisodeSource and gives
/// the finished record to an EpisodeSink. The source and the sink say where
/// the work comes from and goes to (a local queue and the journal for
/// `dcmstress run`; the coordinator rank for an MPI worker), so the pool and
/// the episodes know nothing of how they are distributed.

#include <atomic>
#include <cstddef>
#include <mutex>
#include <optional>
#include <vector>

#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/campaign/episode_record.hpp"
#include "dcmstress/campaign/robot_assets.hpp"

namespace dcmstress::campaign {

/// Where a pool takes its episodes from; next() is called from any pool thread.
class EpisodeSource {
 public:
  virtual ~EpisodeSource() = default;
  /// The index of the next episode to run, or nothing when there is no more work.
  virtual std::optional<std::size_t> next() = 0;
};

/// Where a pool puts its finished episodes; finished() is called from any pool thread.
class EpisodeSink {
 public:
  virtual ~EpisodeSink() = default;
  /// Takes a finished episode.
  virtual void finished(const EpisodeRecord& record) = 0;
};

/// A fixed list of episode indices handed out in order, once each; close()
/// ends it early (thread-safe).
class EpisodeQueue final : public EpisodeSource {
 public:
  explicit EpisodeQueue(std::vector<std::size_t> indices) : indices_(std::move(indices)) {}
  std::optional<std::size_t> next() override;
  void close();

 private:
  std::mutex mutex_;
  std::vector<std::size_t> indices_;
  std::size_t next_ = 0;
};

struct PoolOptions {
  unsigned threads = 1;                       ///< the calling thread is one of them
  const std::atomic<bool>* stop = nullptr;    ///< when set, no new episode starts; running ones finish
  std::optional<std::size_t> inject_failure;  ///< test hook: this episode throws instead of running
};

/// Runs one episode of the campaign by index: the real run_episode, or, if
/// it throws, a record of outcome `error` with the message as reason.
EpisodeRecord run_campaign_episode(const RobotAssets& robot, const CampaignSpec& spec, std::size_t index,
                                   const std::optional<std::size_t>& inject_failure);

/// Runs episodes from `source` into `sink` on `options.threads` threads
/// until the source is empty or `stop` is raised; returns when all are done.
/// An exception of the source or the sink (a disk error) stops every thread
/// from starting another episode.
/// @throws the first such exception, once every thread has stopped.
void run_episode_pool(const RobotAssets& robot, const CampaignSpec& spec, EpisodeSource& source, EpisodeSink& sink,
                      const PoolOptions& options);

}  // namespace dcmstress::campaign
