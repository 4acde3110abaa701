#pragma once
/// @file
/// An episode observer that keeps every tick, for `dcmstress episode`'s
/// time series (CSV) and its figure of the DCM like the seed paper's Figs. 2,
/// 4 and 6 (SVG).

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dcmstress/control/walking_controller.hpp"
#include "dcmstress/episode/run_episode.hpp"

namespace dcmstress::episode {

/// Records every tick for the outputs.
class EpisodeRecorder : public EpisodeObserver {
 public:
  void on_start(const EpisodeTimeline& timeline) override { timeline_ = timeline; }
  void on_tick(const TickRecord& record) override;

  const EpisodeTimeline& timeline() const { return timeline_; }
  /// The time series as CSV, one row per tick, header first.
  std::string csv() const;
  /// DCM x and y against the planned and reference DCM, phase changes and the perturbation windows.
  std::string figure_svg(const std::string& title) const;

 private:
  struct Row {
    double t;
    control::TickLog log;
    std::array<Eigen::Vector3d, 2> f_W_measured;
    bool push, disturbance;
  };
  EpisodeTimeline timeline_;
  std::vector<Row> rows_;
};

}  // namespace dcmstress::episode
