#pragma once
/// @file
/// A whole-body episode run in two parts, so that episodes which agree on
/// everything but their perturbations can share the simulation of what comes
/// before the first one (docs/campaigns.md, "Shared prefixes"). A run is
/// built from a prefix: a spec whose perturbations are ignored. It advances
/// unperturbed, then takes one member's perturbations (branch) and runs to
/// that member's end (finish). Nothing it has simulated before the branch
/// depends on the perturbations: forces act only inside their windows, the
/// controller never sees them, and the judgement and the time to recover are
/// set at the branch. So a member branched after k steps ends exactly as
/// run_episode() ends it, as long as k is at most shared_steps() of the
/// member; run_episode() is this class with k = 0.

#include <memory>

#include "dcmstress/episode/episode_result.hpp"
#include "dcmstress/episode/episode_spec.hpp"
#include "dcmstress/episode/run_episode.hpp"
#include "dcmstress/robot/robot_assets.hpp"

namespace dcmstress::episode {

/// The spec without its perturbations: what members of one prefix share.
EpisodeSpec prefix_of(EpisodeSpec spec);

/// Physics steps the member can share with the other members of its prefix:
/// the whole steps before its first perturbation less one, so that no
/// rounding of a window start lets a part of a force into a shared step. 0
/// when it has no perturbation, when its judgement could come before them
/// (max_time), or when its timeline is invalid (the error is then raised by
/// the branch, exactly as by run_episode()).
long shared_steps(const robot::RobotAssets& robot, const EpisodeSpec& member);

class EpisodeRun {
 public:
  /// Builds the world, the plan and the controller of `prefix` (its
  /// perturbations are ignored) on a whole-body engine, and stands the robot
  /// at its nominal stance. Never throws for the spec: what a spec cannot
  /// run is raised by branch().
  /// @throws std::invalid_argument on the lip engine (run_episode() runs it).
  EpisodeRun(const robot::RobotAssets& robot, const EpisodeSpec& prefix);
  ~EpisodeRun();
  EpisodeRun(const EpisodeRun&) = delete;
  EpisodeRun& operator=(const EpisodeRun&) = delete;

  /// Simulates unperturbed control ticks until `steps` physics steps have
  /// run, or the episode has ended (a fall or a non-finite state). Steps
  /// already run are not run again: a smaller count does nothing.
  /// @throws std::logic_error after branch().
  void advance_to(long steps);

  /// Physics steps run so far.
  long steps() const noexcept;

  /// Makes the run the member's episode: its perturbations, its judgement,
  /// and the observer of the ticks to come (on_start is called here).
  /// @throws dcmstress::InputError for a spec that cannot run (as run_episode());
  ///   std::logic_error if the member's prefix is not the run's, if it is
  ///   branched twice, or after more than shared_steps() of the member.
  void branch(const EpisodeSpec& member, EpisodeObserver* observer = nullptr);

  /// Runs the member to its end and returns its result (once).
  /// @throws std::logic_error before branch() or when called twice.
  EpisodeResult finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace dcmstress::episode
