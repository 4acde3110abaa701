#pragma once
/// @file
/// What both episode runners measure at every tick of an episode, and the
/// rule that judges it: the DCM error (largest, RMS over the walk, and when
/// it was last over the bound), the footstep adjustments and touchdowns, the
/// recovery steps and the time to recover (episode_result.hpp).

#include <optional>

#include <Eigen/Core>

#include "dcmstress/control/reference_pipeline.hpp"
#include "dcmstress/episode/episode_result.hpp"
#include "dcmstress/episode/episode_spec.hpp"
#include "dcmstress/episode/episode_timeline.hpp"

namespace dcmstress::episode {

class EpisodeMeter {
 public:
  EpisodeMeter(const EpisodeSpec& spec, const EpisodeTimeline& timeline) noexcept;

  /// One tick at episode time t: the measured, reference and planned DCM
  /// (m), the adjustment of the next footstep after clamping (m), and the
  /// touchdown of this tick, if any. Allocation-free but for the touchdown.
  void tick(double t, const Eigen::Vector3d& xi_W, const Eigen::Vector3d& xi_W_ref, const Eigen::Vector3d& xi_W_plan,
            const Eigen::Vector2d& dp, const std::optional<control::Touchdown>& touchdown, EpisodeResult& result);

  /// Sets the start of the earliest perturbation (s, episode time; none:
  /// unperturbed), from which the time to recover counts. It is read only by
  /// finish(), so it may be set after ticks that came before the perturbation.
  void perturbed_from(std::optional<double> t_first_perturbation) noexcept {
    t_first_perturbation_ = t_first_perturbation;
  }

  /// True if |xi - xi_plan| has stayed within the bound for the hold time
  /// before episode time t (the judgement's rule).
  bool settled(double t) const noexcept;

  /// Completes the result after its outcome is set: the RMS DCM error and
  /// the time to recover.
  void finish(EpisodeResult& result) const;

 private:
  double bound_ = 0.0;                          // m, Termination::dcm_error_bound
  double hold_time_ = 0.0;                      // s
  double walk_start_ = 0.0;                     // s
  double walk_end_ = 0.0;                       // s
  std::optional<double> t_first_perturbation_;  // s, start of the earliest perturbation
  double t_over_bound_ = 0.0;                   // s, last tick with |xi - xi_plan| over the bound
  std::optional<double> t_back_;                // s, the first tick under the bound after the last one over it
  bool over_ = false;
  double sum_e2_ = 0.0;  // m^2
  long n_e_ = 0;
  double largest_dp_ = 0.0;  // m, of the footstep swinging next, since the last touchdown
};

}  // namespace dcmstress::episode
