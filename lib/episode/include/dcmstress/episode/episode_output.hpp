#pragma once
/// @file
/// What `dcmstress episode` writes: the time series (CSV), summary.json and a
/// figure of the DCM (SVG).

#include <filesystem>

#include <nlohmann/json_fwd.hpp>

#include "dcmstress/episode/episode_recorder.hpp"
#include "dcmstress/episode/episode_result.hpp"
#include "dcmstress/episode/episode_spec.hpp"

namespace dcmstress::episode {

/// summary.json: the outcome and the metrics of the episode.
nlohmann::json summary_json(const EpisodeSpec& spec, const EpisodeResult& result);

/// Writes timeseries.csv, summary.json and dcm.svg into `out` (created if
/// needed); each file appears whole (written aside, then renamed).
void write_episode_outputs(const std::filesystem::path& out, const EpisodeSpec& spec, const EpisodeResult& result,
                           const EpisodeRecorder& recorder);

}  // namespace dcmstress::episode
