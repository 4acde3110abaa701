#pragma once
/// @file
/// Shards of a numbered set of tasks, and what a run of one shard still has
/// to do given the tasks its journal already holds.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace dcmstress::executor {

/// Shard K of N (K in [0, N)): the tasks whose index is K modulo N.
struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
  bool contains(std::size_t task) const { return task % count == index; }
  /// "K/N".
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// "K/N" with 0 <= K < N.
/// @throws dcmstress::InputError naming `where`.
Shard parse_shard(const std::string& text, const std::string& where);

/// The counts of a run of a shard.
struct RunReport {
  std::size_t total = 0;  ///< tasks of the shard
  std::size_t done = 0;   ///< in the journal now
  std::size_t ran = 0;    ///< by this run
  bool complete() const { return done == total; }
};

/// What a run of a shard has to do: its counts so far and the tasks the
/// journal lacks, in index order.
struct PendingTasks {
  RunReport report;  ///< total and done; ran = 0
  std::vector<std::size_t> todo;
};

/// The tasks of the shard of `total` for which `done` is false (a predicate
/// over the task index, such as a journal's bitmap of finished tasks).
PendingTasks pending_tasks(std::size_t total, const Shard& shard, const std::function<bool(std::size_t)>& done);

}  // namespace dcmstress::executor
