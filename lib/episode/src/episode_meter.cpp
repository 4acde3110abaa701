#include "episode_meter.hpp"

#include <algorithm>
#include <cmath>

namespace dcmstress::episode {

EpisodeMeter::EpisodeMeter(const EpisodeSpec& spec, const EpisodeTimeline& timeline) noexcept
    : bound_(spec.termination.dcm_error_bound),
      hold_time_(spec.termination.hold_time),
      walk_start_(timeline.walk_start),
      walk_end_(timeline.walk_end) {
  if (timeline.push) t_first_perturbation_ = timeline.push->first;
  if (timeline.disturbance)
    t_first_perturbation_ =
        std::min(t_first_perturbation_.value_or(timeline.disturbance->first), timeline.disturbance->first);
}

void EpisodeMeter::tick(double t, const Eigen::Vector3d& xi_W, const Eigen::Vector3d& xi_W_ref,
                        const Eigen::Vector3d& xi_W_plan, const Eigen::Vector2d& dp,
                        const std::optional<control::Touchdown>& touchdown, EpisodeResult& result) {
  const double e = (xi_W - xi_W_ref).head<2>().norm();
  result.max_dcm_error = std::max(result.max_dcm_error, e);
  if (t >= walk_start_ && t <= walk_end_) {
    sum_e2_ += e * e;
    ++n_e_;
  }
  const bool over = (xi_W - xi_W_plan).head<2>().norm() > bound_;
  if (over) {
    t_over_bound_ = t;
    t_back_.reset();
  } else if (over_) {
    t_back_ = t;
  }
  over_ = over;

  const double adjustment = dp.norm();
  result.max_step_adjustment = std::max(result.max_step_adjustment, adjustment);
  largest_dp_ = std::max(largest_dp_, adjustment);
  if (touchdown) {
    result.touchdowns.push_back({touchdown->footstep, t, touchdown->p_W_target, touchdown->p_W_landed,
                                 touchdown->yaw_target, touchdown->yaw_landed});
    ++result.steps_completed;
    if (largest_dp_ > kRecoveryStepAdjustment) ++result.indicators.recovery_steps;
    largest_dp_ = 0.0;
  }
}

bool EpisodeMeter::settled(double t) const noexcept { return t - t_over_bound_ >= hold_time_; }

void EpisodeMeter::finish(EpisodeResult& result) const {
  result.rms_dcm_error = n_e_ > 0 ? std::sqrt(sum_e2_ / static_cast<double>(n_e_)) : 0.0;
  if (result.outcome != Outcome::Recovered || !t_first_perturbation_) return;
  const double t_back = t_back_.value_or(*t_first_perturbation_);
  result.indicators.time_to_recover = std::max(0.0, t_back - *t_first_perturbation_);
}

}  // namespace dcmstress::episode
