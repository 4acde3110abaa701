#pragma once
/// @file
/// The journal of a max-push run (max_push_journal.csv in the output
/// folder): the header "search,impulse,outcome,reason", then one row per
/// finished episode in completion order (executor/line_journal.hpp: one
/// write(2) a row, a torn last line dropped on reopening). Searches are
/// deterministic, so a resumed search replays its journalled trials and
/// runs only the rest.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "dcmstress/episode/episode_result.hpp"
#include "dcmstress/executor/line_journal.hpp"

namespace dcmstress::maxpush {

/// One episode of a search.
struct TrialRecord {
  std::size_t search = 0;  ///< search index (max_push_spec.hpp)
  double impulse = 0.0;    ///< N s
  episode::Outcome outcome = episode::Outcome::Error;
  std::string reason;  ///< without commas, quotes or line breaks
};

class MaxPushJournal {
 public:
  /// Opens `file` for appending, creating it with the header if missing, and
  /// reads the rows already in it.
  /// @throws dcmstress::InputError if a row is not a journal row of `searches` searches.
  MaxPushJournal(std::filesystem::path file, std::size_t searches);

  /// Appends a record (thread-safe; its reason cleaned); on disk when this returns.
  void append(TrialRecord record);

  /// The records read when the journal was opened.
  const std::vector<TrialRecord>& previous() const { return previous_; }

 private:
  executor::LineJournal journal_;
  std::vector<TrialRecord> previous_;
};

}  // namespace dcmstress::maxpush
