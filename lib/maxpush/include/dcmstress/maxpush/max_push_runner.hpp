#pragma once
/// @file
/// Runs the searches of a max-push spec on a pool of threads, each thread
/// taking the next search (strategy x direction x timing) as it frees up;
/// a search's episodes run one after the other (each bisection step needs
/// the outcome before it), alone or branched from the thread's shared prefix
/// (trial_runner.hpp). Every episode is the real episode::run_episode and ends
/// as soon as its outcome is decided; one that throws counts as `error`,
/// which the search treats as not recovered. Results depend only on the
/// spec, never on threads or order.

#include <atomic>
#include <cstddef>
#include <vector>

#include "dcmstress/executor/observer.hpp"
#include "dcmstress/maxpush/max_push_journal.hpp"
#include "dcmstress/maxpush/max_push_search.hpp"
#include "dcmstress/maxpush/max_push_spec.hpp"
#include "dcmstress/robot/robot_assets.hpp"

namespace dcmstress::maxpush {

/// A finished search.
struct SearchRow {
  std::size_t index = 0;
  SearchPoint point;
  SearchResult result;
  std::size_t errors = 0;  ///< episodes of the search that ended in `error`
};

/// Told of every finished search (one at a time).
using MaxPushObserver = executor::Observer<SearchRow>;

struct MaxPushRunOptions {
  unsigned threads = 1;
  const std::atomic<bool>* stop = nullptr;  ///< when set, no new episode starts; running ones finish
  MaxPushObserver* observer = nullptr;
  bool shared_prefix = true;  ///< branch trials from shared prefixes (trial_runner.hpp)
};

struct MaxPushReport {
  std::size_t total = 0;         ///< searches
  std::size_t episodes_run = 0;  ///< by this call (the journal's are replayed)
  std::vector<SearchRow> rows;   ///< the finished searches, by index
  bool complete() const { return rows.size() == total; }
};

/// Runs every search, replaying the trials the journal holds.
MaxPushReport run_max_push(const robot::RobotAssets& robot, const MaxPushSpec& spec, MaxPushJournal& journal,
                           const MaxPushRunOptions& options);

}  // namespace dcmstress::maxpush
