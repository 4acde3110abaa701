#pragma once
/// @file
/// What `dcmstress episode` writes: the time series (CSV), summary.json and a
/// figure of the DCM like the seed paper's Figs. 2, 4 and 6 (SVG).

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "dcmstress/campaign/episode.hpp"

namespace dcmstress::campaign {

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

/// summary.json: the outcome and the metrics of the episode.
nlohmann::json summary_json(const EpisodeSpec& spec, const EpisodeResult& result);

/// Writes timeseries.csv, summary.json and dcm.svg into `out` (created if
/// needed); each file appears whole (written aside, then renamed).
void write_episode_outputs(const std::filesystem::path& out, const EpisodeSpec& spec, const EpisodeResult& result,
                           const EpisodeRecorder& recorder);

/// Writes `text` to `file` atomically (a sibling temporary, then a rename).
void write_file_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace dcmstress::campaign
