#pragma once
/// @file
/// The trial episodes of one pool thread of a max-push search: each run
/// alone, or, with shared prefixes, branched from the thread's
/// campaign::PrefixTrunk (the trials of a search differ only in their push,
/// so they share the walk before it; searches that differ only in direction
/// share it too). Either way a trial ends exactly as it would alone.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "dcmstress/campaign/prefix_trunk.hpp"
#include "dcmstress/episode/episode_result.hpp"
#include "dcmstress/episode/episode_spec.hpp"
#include "dcmstress/maxpush/max_push_spec.hpp"
#include "dcmstress/robot/robot_assets.hpp"

namespace dcmstress::maxpush {

/// How a trial ended: its outcome, and its reason (an episode that threw:
/// `error`, with the message).
struct TrialOutcome {
  episode::Outcome outcome = episode::Outcome::Error;
  std::string reason;
};

/// The physics steps every trial of search `index` can share: those before
/// its push at the earliest offset a curve's jitter can give it.
long search_shared_steps(const MaxPushSpec& spec, const robot::RobotAssets& robot, std::size_t index);

/// Every search index, ordered by strategy, then shared steps, then index:
/// the order in which each thread's trunk only moves forward.
std::vector<std::size_t> searches_by_prefix(const MaxPushSpec& spec, const robot::RobotAssets& robot);

class TrialRunner {
 public:
  /// The episode of a request (called in the thread and in its trunk's children).
  using EpisodeOf = std::function<episode::EpisodeSpec(std::string_view request)>;

  /// `shared`: branch the trials from a trunk (never on the reduced model).
  TrialRunner(const robot::RobotAssets& robot, bool shared, EpisodeOf episode_of);

  /// The trial of `request`, branched after at most `max_steps` shared
  /// steps (fewer if the trial shares fewer: episode::shared_steps).
  /// @throws std::runtime_error if a child process died.
  TrialOutcome run(const std::string& request, long max_steps);

 private:
  const robot::RobotAssets& robot_;
  bool shared_;
  EpisodeOf episode_of_;
  campaign::PrefixTrunk trunk_;
};

}  // namespace dcmstress::maxpush
