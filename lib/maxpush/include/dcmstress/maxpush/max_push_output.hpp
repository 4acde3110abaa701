#pragma once
/// @file
/// The output folder of `dcmstress max-push`:
///   campaign.toml          the campaign file as given
///   campaign.json          the resolved campaign with its [max_push] settings and timings
///   manifest.json          build, host, command, times, threads, counts
///   max_push_journal.csv   every episode of the searches, in completion order
///   max_push.csv           one row per strategy x direction x push timing (search order):
///                          strategy, direction_deg, step, support (SS|DS), offset (s),
///                          campaign_timing (1: the campaign's own), phase_sample (1: of the
///                          phase sample), max_recovered (N s, 0 if censored below), min_fell
///                          (N s, empty if censored above), censored (none|below|above),
///                          tolerance (N s), episodes, errors
///   max_push_summary.csv   one row per strategy x direction: phases (timings in the
///                          sample), min, median, max of max_recovered over them, and
///                          campaign_max_recovered, campaign_min_fell, campaign_censored
///   report.md              the tables
///   max_push.svg           polar plot like the seed paper's Fig. 5
/// Everything but manifest.json and the journal depends only on the spec and
/// the searches' outcomes, never on threads or completion order.

#include <filesystem>
#include <string>
#include <vector>

#include "dcmstress/maxpush/max_push_runner.hpp"
#include "dcmstress/maxpush/max_push_spec.hpp"

namespace dcmstress::maxpush {

/// campaign.json's text.
std::string resolved_max_push_json(const MaxPushSpec& spec);

/// The header line of max_push.csv, with its line break.
std::string max_push_csv_header();

struct MaxPushRunInfo {
  std::string command;         ///< the command line
  std::string started, ended;  ///< UTC, ISO 8601
  unsigned threads = 1;
  std::size_t searches_done = 0, episodes_run = 0;
  bool interrupted = false;
  bool shared_prefix = false;  ///< trials branched from shared prefixes (trial_runner.hpp)
};

/// manifest.json.
void write_max_push_manifest(const std::filesystem::path& out, const MaxPushSpec& spec, const MaxPushRunInfo& info);

/// max_push.csv, max_push_summary.csv, report.md and max_push.svg from every search's row (by index).
void write_max_push_results(const std::filesystem::path& out, const MaxPushSpec& spec,
                            const std::vector<SearchRow>& rows);

/// The Markdown tables of report.md (also printed by `dcmstress max-push`).
std::string max_push_markdown(const MaxPushSpec& spec, const std::vector<SearchRow>& rows);

}  // namespace dcmstress::maxpush
