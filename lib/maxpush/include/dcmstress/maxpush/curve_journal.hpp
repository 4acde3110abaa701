#pragma once
/// @file
/// The journal of a recovery-curve run (curve_journal.csv in the output
/// folder): the header "search,trial,impulse,offset,outcome,reason", with a
/// column per nuisance (curve_nuisance.hpp) after offset, then one row per
/// finished episode in completion order (executor/line_journal.hpp, as
/// max_push_journal.hpp); the drawn values as shortest round-trip decimals.
/// A search's trials are numbered in the order its design asks for them
/// (curve_search.hpp), so a resumed search replays its journalled trials by
/// number and runs only the rest.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "dcmstress/episode/episode_result.hpp"
#include "dcmstress/executor/line_journal.hpp"

namespace dcmstress::maxpush {

/// One episode of a curve search.
struct CurveRecord {
  std::size_t search = 0;  ///< search index (max_push_spec.hpp)
  std::size_t trial = 0;   ///< trial number within the search
  double impulse = 0.0;    ///< N s
  double offset = 0.0;     ///< s into the phase, the jittered push offset
  episode::Outcome outcome = episode::Outcome::Error;
  std::string reason;            ///< without commas, quotes or line breaks
  std::vector<double> nuisance;  ///< the drawn value of each nuisance, in the spec's order
};

class CurveJournal {
 public:
  /// Opens `file` for appending, creating it with the header (a column for each
  /// of `nuisances`, their names) if missing, and reads the rows already in it.
  /// @throws dcmstress::InputError if the header or a row is not of `searches` searches with these nuisances.
  CurveJournal(std::filesystem::path file, std::size_t searches, const std::vector<std::string>& nuisances = {});

  /// Appends a record (thread-safe; its reason cleaned); on disk when this returns.
  void append(CurveRecord record);

  /// The records read when the journal was opened.
  const std::vector<CurveRecord>& previous() const { return previous_; }

 private:
  executor::LineJournal journal_;
  std::vector<CurveRecord> previous_;
};

}  // namespace dcmstress::maxpush
