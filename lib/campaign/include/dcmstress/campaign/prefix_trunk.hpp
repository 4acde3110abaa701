#pragma once
/// @file
/// The trunk of one pool thread's shared prefixes (docs/campaigns.md,
/// "Shared prefixes"): a forked child that advances an episode::EpisodeRun of
/// a prefix, unperturbed, and forks from it every member episode at the
/// member's shared steps. The member runs its perturbations to its end in
/// that grandchild, so the trunk stays unperturbed for the next member, and
/// ends exactly as it would alone (fork copies the whole state). A member
/// of another prefix, or one that shares fewer steps than the trunk has
/// run, gets a new trunk: callers order members by prefix, then by shared
/// steps, so each trunk only moves forward.
///
/// The calling thread never simulates: a lock of a physics engine held by
/// one thread could stay held in another thread's child. It sends requests
/// and gets the members' answers back as text.

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "dcmstress/campaign/campaign_runner.hpp"
#include "dcmstress/episode/episode_spec.hpp"
#include "dcmstress/executor/fork_server.hpp"
#include "dcmstress/robot/robot_assets.hpp"

namespace dcmstress::campaign {

class PrefixTrunk {
 public:
  /// In the member's own process: the answer to `request`, whose episode
  /// `run` runs (it branches the trunk into the member and finishes it).
  using Answer = std::function<std::string(std::string_view request, const EpisodeRunner& run)>;

  PrefixTrunk(const robot::RobotAssets& robot, Answer answer) : robot_(robot), answer_(std::move(answer)) {}

  /// The answer to `request`, whose member has the prefix `prefix`
  /// (episode::prefix_of) and shares `steps` physics steps with it
  /// (episode::shared_steps; 0 for a member to run from the start).
  /// @throws std::runtime_error if a child process died.
  std::string call(const episode::EpisodeSpec& prefix, long steps, std::string_view request);

 private:
  const robot::RobotAssets& robot_;
  Answer answer_;
  std::optional<executor::ForkServer> server_;
  episode::EpisodeSpec prefix_;
  long steps_ = 0;  ///< where the trunk is
};

}  // namespace dcmstress::campaign
