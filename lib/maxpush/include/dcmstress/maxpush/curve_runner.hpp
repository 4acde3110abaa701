#pragma once
/// @file
/// Runs the recovery-curve searches of a max-push spec (method curve) on a
/// pool of threads, as max_push_runner.hpp runs bisections: each thread takes
/// the next search (strategy x direction x timing) as it frees up, and a
/// search's trials run one after the other. Trial k of search i pushes at
/// the timing's offset jittered by draw k of the counter-based stream (seed,
/// i) (campaign/counter_random.hpp), with each nuisance drawn from its own
/// stream (curve_nuisance.hpp), so every trial, and so every search, depends
/// only on the spec, never on threads, order or --resume.

#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include "dcmstress/episode/episode_spec.hpp"
#include "dcmstress/executor/observer.hpp"
#include "dcmstress/maxpush/curve_journal.hpp"
#include "dcmstress/maxpush/curve_search.hpp"
#include "dcmstress/maxpush/max_push_spec.hpp"
#include "dcmstress/robot/robot_assets.hpp"

namespace dcmstress::maxpush {

/// A finished curve search.
struct CurveRow {
  std::size_t index = 0;
  SearchPoint point;
  CurveResult result;
  std::size_t errors = 0;  ///< episodes of the search that ended in `error` (counted as falls)
};

/// Told of every finished search (one at a time).
using CurveObserver = executor::Observer<CurveRow>;

struct CurveRunOptions {
  unsigned threads = 1;
  const std::atomic<bool>* stop = nullptr;  ///< when set, no new episode starts; running ones finish
  CurveObserver* observer = nullptr;
  bool shared_prefix = true;  ///< branch trials from shared prefixes (trial_runner.hpp)
};

struct CurveReport {
  std::size_t total = 0;         ///< searches
  std::size_t episodes_run = 0;  ///< by this call (the journal's are replayed)
  std::vector<CurveRow> rows;    ///< the finished searches, by index
  bool complete() const { return rows.size() == total; }
};

/// s: the push offset of trial `trial` of search `index`: the timing's offset
/// + offset_jitter (2u - 1), u uniform draw `trial` of stream (seed, index).
double jittered_offset(const MaxPushSpec& spec, std::size_t index, std::size_t trial);

/// The value of each nuisance of the spec (its order) in trial `trial` of search `index`.
std::vector<double> nuisance_values(const MaxPushSpec& spec, std::size_t index, std::size_t trial);

/// The names of the spec's nuisances, the journal's columns.
std::vector<std::string> nuisance_names(const MaxPushSpec& spec);

/// The episode of trial `trial` of search `index` at an impulse.
episode::EpisodeSpec curve_episode(const MaxPushSpec& spec, std::size_t index, double impulse, std::size_t trial);

/// Runs every search, replaying the trials the journal holds.
/// @throws dcmstress::InputError if a journalled trial's impulse, offset or
///   drawn nuisance is not the one this campaign asks for.
CurveReport run_curves(const robot::RobotAssets& robot, const MaxPushSpec& spec, CurveJournal& journal,
                       const CurveRunOptions& options);

}  // namespace dcmstress::maxpush
