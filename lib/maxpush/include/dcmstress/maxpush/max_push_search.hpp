#pragma once
/// @file
/// The largest recoverable push impulse of one setting, by bisection over a
/// trial that runs an episode at an impulse and tells whether the robot
/// recovered. Pure logic: the trial is a callable (the real one runs Bullet).
///
/// The rule. Recovery need not be monotonic in the impulse, so the search
/// reports a bracket, not a threshold:
///   1. trial(min): if it falls, the result is censored below: max_recovered
///      = 0, min_fell = min (1 episode);
///   2. trial(max): if it recovers, the result is censored above:
///      max_recovered = max, no min_fell (2 episodes);
///   3. otherwise lo = min (recovered), hi = max (fell); while hi - lo >
///      tolerance: mid = lo + (hi - lo) / 2, lo = mid if trial(mid)
///      recovers, else hi = mid.
/// max_recovered = lo is the largest recovered impulse found and min_fell =
/// hi the smallest falling one above it, hi - lo <= tolerance. With a
/// non-monotonic recovery this is one transition from recovering to falling
/// between min and max, not necessarily the highest: some impulse above hi
/// may recover again (or one between min and lo fall), which no bisection
/// can see.
/// Every trial impulse is a pure function of (min, max, tolerance) and the
/// outcomes before it, so equal outcomes give equal searches.

#include <cstddef>
#include <functional>
#include <optional>
#include <string_view>

namespace dcmstress::maxpush {

/// N s.
struct ImpulseRange {
  double min = 1.0;        ///< > 0, expected to recover
  double max = 65.0;       ///< > min, expected to fall
  double tolerance = 0.5;  ///< > 0, the bracket's width at the end
};

enum class Censoring {
  None,   ///< min recovered, max fell: a bracket of width <= tolerance
  Below,  ///< min already fell
  Above,  ///< max still recovered
};

std::string_view to_string(Censoring censoring) noexcept;

struct SearchResult {
  double max_recovered = 0.0;      ///< N s; 0 when censored below
  std::optional<double> min_fell;  ///< N s; none when censored above
  Censoring censoring = Censoring::None;
  std::size_t episodes = 0;  ///< trials run
};

/// A trial: whether the robot recovers from a push of this impulse; nullopt
/// when the search must stop (an interruption) before running it.
using ImpulseTrial = std::function<std::optional<bool>(double impulse)>;

/// The search; nullopt if a trial asked to stop.
std::optional<SearchResult> search_max_push(const ImpulseRange& range, const ImpulseTrial& trial);

}  // namespace dcmstress::maxpush
