#include "dcmstress/maxpush/max_push_output.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "dcmstress/campaign/campaign_output.hpp"
#include "dcmstress/campaign/campaign_plan.hpp"
#include "dcmstress/campaign/push_columns.hpp"
#include "dcmstress/control/strategy.hpp"
#include "dcmstress/control/whole_body_kind.hpp"
#include "dcmstress/executor/manifest.hpp"
#include "dcmstress/io/csv_fields.hpp"
#include "dcmstress/io/svg_polar_plot.hpp"
#include "dcmstress/io/text_file.hpp"
#include "dcmstress/sim/engine_kind.hpp"
#include "nuisance_json.hpp"

namespace dcmstress::maxpush {
namespace {

namespace fs = std::filesystem;

const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

/// The units max_push.csv and max_push_summary.csv also give the impulses in, after their other columns.
constexpr campaign::PushUnit kOtherUnits[] = {campaign::PushUnit::DeltaV, campaign::PushUnit::DcmOffset};

/// An impulse (N s) in `unit` for the spec's robot.
std::string in_unit(const MaxPushSpec& spec, campaign::PushUnit unit, double impulse) {
  return io::round_trip_text(campaign::require_push_scale(spec.campaign).from_impulse(unit, impulse));
}

const char* support_text(dcm::Support support) { return support == dcm::Support::Single ? "SS" : "DS"; }

std::string timing_text(const episode::PhaseTime& at) {
  return "step " + std::to_string(at.step) + " " + support_text(at.support) + " + " + io::round_trip_text(at.offset) +
         " s";
}

/// The min, median and max of max_recovered over the phase sample of one strategy and direction.
struct DirectionSummary {
  std::size_t phases = 0;
  double min = 0.0, median = 0.0, max = 0.0;
  const SearchRow* campaign = nullptr;
};

DirectionSummary summarize(const MaxPushSpec& spec, const std::vector<SearchRow>& rows, std::size_t strategy,
                           std::size_t direction) {
  DirectionSummary s;
  std::vector<double> values;
  const std::size_t first = (strategy * spec.directions.size() + direction) * spec.timings.size();
  for (std::size_t t = 0; t < spec.timings.size(); ++t) {
    const SearchRow& row = rows.at(first + t);
    if (spec.timings[t].campaign) s.campaign = &row;
    if (spec.timings[t].sampled) values.push_back(row.result.max_recovered);
  }
  std::sort(values.begin(), values.end());
  s.phases = values.size();
  s.min = values.front();
  s.max = values.back();
  const std::size_t n = values.size();
  s.median = n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2.0;
  return s;
}

/// "20.5 / 21" (recovered / fell), ">= 65" (censored above) or "< 1" (below).
std::string bracket_text(const SearchResult& r) {
  if (r.censoring == Censoring::Above) return ">= " + io::round_trip_text(r.max_recovered);
  if (r.censoring == Censoring::Below) return "< " + io::round_trip_text(*r.min_fell);
  return io::round_trip_text(r.max_recovered) + " / " + io::round_trip_text(*r.min_fell);
}

/// The largest recovered impulse as a CoM velocity change and a DCM offset, "0.368 m/s, 0.109 m" (3 digits).
std::string converted_text(const MaxPushSpec& spec, const SearchResult& r) {
  const campaign::PushScale& scale = campaign::require_push_scale(spec.campaign);
  return campaign::push_text(scale.from_impulse(campaign::PushUnit::DeltaV, r.max_recovered)) + " m/s, " +
         campaign::push_text(scale.from_impulse(campaign::PushUnit::DcmOffset, r.max_recovered)) + " m";
}

std::string summary_csv(const MaxPushSpec& spec, const std::vector<SearchRow>& rows) {
  std::string csv =
      "strategy,engine,direction_deg,phases,min,median,max,campaign_max_recovered,campaign_min_fell,campaign_censored,"
      "min_delta_v,median_delta_v,max_delta_v,min_dcm_offset,median_dcm_offset,max_dcm_offset\n";
  const std::string engine(sim::engine_name(spec.campaign.base.engine));
  for (std::size_t s = 0; s < spec.campaign.strategies.size(); ++s)
    for (std::size_t d = 0; d < spec.directions.size(); ++d) {
      const DirectionSummary sum = summarize(spec, rows, s, d);
      const SearchResult& c = sum.campaign->result;
      csv += control::strategy_name(spec.campaign.strategies[s]) + "," + engine + "," +
             io::round_trip_text(spec.directions[d]) + "," + std::to_string(sum.phases) + "," +
             io::round_trip_text(sum.min) + "," + io::round_trip_text(sum.median) + "," + io::round_trip_text(sum.max) +
             "," + io::round_trip_text(c.max_recovered) + "," + (c.min_fell ? io::round_trip_text(*c.min_fell) : "") +
             "," + std::string(to_string(c.censoring));
      for (campaign::PushUnit unit : kOtherUnits)
        for (double v : {sum.min, sum.median, sum.max}) csv.append(",").append(in_unit(spec, unit, v));
      csv += "\n";
    }
  return csv;
}

std::string csv_rows(const MaxPushSpec& spec, const std::vector<SearchRow>& rows) {
  std::string csv = max_push_csv_header();
  const std::string engine(sim::engine_name(spec.campaign.base.engine));
  for (const SearchRow& row : rows) {
    const PushTiming& timing = spec.timings[row.point.timing];
    const SearchResult& r = row.result;
    csv += control::strategy_name(spec.campaign.strategies[row.point.strategy]) + "," + engine + "," +
           io::round_trip_text(spec.directions[row.point.direction]) + "," + std::to_string(timing.at.step) + "," +
           support_text(timing.at.support) + "," + io::round_trip_text(timing.at.offset) + "," +
           (timing.campaign ? "1" : "0") + "," + (timing.sampled ? "1" : "0") + "," +
           io::round_trip_text(r.max_recovered) + "," + (r.min_fell ? io::round_trip_text(*r.min_fell) : "") + "," +
           std::string(to_string(r.censoring)) + "," + io::round_trip_text(spec.range.tolerance) + "," +
           std::to_string(r.episodes) + "," + std::to_string(row.errors);
    for (campaign::PushUnit unit : kOtherUnits) {
      csv.append(",").append(in_unit(spec, unit, r.max_recovered));
      csv.append(",").append(r.min_fell ? in_unit(spec, unit, *r.min_fell) : std::string());
    }
    csv += "\n";
  }
  return csv;
}

io::PolarPlot polar_plot(const MaxPushSpec& spec, const std::vector<SearchRow>& rows) {
  io::PolarPlot plot;
  plot.title = "Largest recoverable push on " + spec.campaign.base.push->link + " (" +
               io::round_trip_text(spec.campaign.base.push->force.duration) + " s), " +
               timing_text(spec.timings.front().at) +
               (spec.samples_phases() ? " and " + std::to_string(spec.timings.size() - 1) + " more timings" : "");
  plot.radius_label = "impulse [N s] (the largest recovered, robot heading up)";
  plot.compass = {"forward", "left", "backward", "right"};
  for (std::size_t s = 0; s < spec.campaign.strategies.size(); ++s) {
    const std::string name = control::strategy_name(spec.campaign.strategies[s]);
    const char* colour = kColours[s % std::size(kColours)];
    io::PolarSeries at_campaign, median;
    at_campaign.label = name + (spec.samples_phases() ? ", at the campaign timing" : "");
    at_campaign.dashed = spec.samples_phases();
    median.label = name + ", median over the phases";
    median.band_label = name + ", min to max over the phases";
    at_campaign.color = median.color = colour;
    for (std::size_t d = 0; d < spec.directions.size(); ++d) {
      const DirectionSummary sum = summarize(spec, rows, s, d);
      at_campaign.angle_deg.push_back(spec.directions[d]);
      at_campaign.radius.push_back(sum.campaign->result.max_recovered);
      median.angle_deg.push_back(spec.directions[d]);
      median.radius.push_back(sum.median);
      median.band_low.push_back(sum.min);
      median.band_high.push_back(sum.max);
    }
    if (spec.samples_phases()) plot.series.push_back(std::move(median));
    plot.series.push_back(std::move(at_campaign));
  }
  return plot;
}

/// The robot's conversions of the impulses, for report.md.
std::string robot_scale_text(const MaxPushSpec& spec) {
  const campaign::PushScale& scale = campaign::require_push_scale(spec.campaign);
  return "For " + spec.campaign.base.robot.string() + " (mass " + io::fixed_text(scale.mass, 3) + " kg, b " +
         io::fixed_text(scale.b, 4) + " s) an impulse of 1 N s is a CoM velocity change (impulse / mass) of " +
         campaign::push_text(scale.from_impulse(campaign::PushUnit::DeltaV, 1.0)) +
         " m/s and a DCM offset (b impulse / mass) of " +
         campaign::push_text(scale.from_impulse(campaign::PushUnit::DcmOffset, 1.0)) +
         " m; max_push.csv and max_push_summary.csv give both.\n\n";
}

std::string phase_sample_text(const MaxPushSpec& spec) {
  if (!spec.samples_phases()) return "no phase sample (the summary's min, median and max are the campaign timing's)";
  std::string steps;
  for (std::size_t step : spec.phase_steps) steps += (steps.empty() ? "" : ", ") + std::to_string(step);
  return "phase sample: step(s) " + steps + ", " + std::to_string(spec.ss_phases) +
         " instant(s) of the single support and " + std::to_string(spec.ds_phases) +
         " of the double support at fractions (k + 0.5)/n of the phase";
}

}  // namespace

std::string max_push_csv_header() {
  return "strategy,engine,direction_deg,step,support,offset,campaign_timing,phase_sample,max_recovered,min_fell,censored,tolerance,"
         "episodes,errors,max_recovered_delta_v,min_fell_delta_v,max_recovered_dcm_offset,min_fell_dcm_offset\n";
}

std::string resolved_max_push_json(const MaxPushSpec& spec) {
  nlohmann::json j = nlohmann::json::parse(campaign::resolved_campaign_json(spec.campaign));
  for (const char* unused : {"seed", "samples", "episodes", "table"}) j.erase(unused);
  j["max_push"] = {
      {"min", spec.range.min},           {"max", spec.range.max},       {"tolerance", spec.range.tolerance},
      {"phase_steps", spec.phase_steps}, {"ss_phases", spec.ss_phases}, {"ds_phases", spec.ds_phases},
      {"searches", search_count(spec)}};
  if (spec.range_unit != campaign::PushUnit::Impulse)  // absent for N s, whose campaign.json is as before
    j["max_push"]["unit"] = to_string(spec.range_unit);
  if (spec.method == SearchMethod::Curve)  // absent for bisection, whose campaign.json is as before
    j["max_push"].update({{"method", "curve"},
                          {"rounds", spec.curve.rounds},
                          {"levels", spec.curve.levels},
                          {"replicas", spec.curve.replicas},
                          {"spread", spec.curve.spread},
                          {"offset_jitter", spec.curve.offset_jitter},
                          {"seed", spec.campaign.seed}});
  if (!spec.nuisances.empty()) j["max_push"]["nuisance"] = nuisances_json(spec.nuisances);  // else as before
  for (const PushTiming& t : spec.timings)
    j["timings"].push_back({{"step", t.at.step},
                            {"support", support_text(t.at.support)},
                            {"offset", t.at.offset},
                            {"campaign", t.campaign},
                            {"sampled", t.sampled}});
  return j.dump(2) + "\n";
}

void write_max_push_manifest(const fs::path& out, const MaxPushSpec& spec, const MaxPushRunInfo& info) {
  nlohmann::json j = executor::manifest_base("dcmstress max-push");
  j.update({{"engine", sim::engine_name(spec.campaign.base.engine)},
            {"command", info.command},
            {"started", info.started},
            {"ended", info.ended},
            {"threads", info.threads},
            {"searches", search_count(spec)},
            {"searches_done", info.searches_done},
            {"episodes_run_now", info.episodes_run},
            {"interrupted", info.interrupted},
            {"shared_prefix", info.shared_prefix}});
  if (spec.campaign.base.controller) j["controller"] = control::to_string(*spec.campaign.base.controller);
  io::write_file_atomically(out / "manifest.json", j.dump(2) + "\n");
}

std::string max_push_markdown(const MaxPushSpec& spec, const std::vector<SearchRow>& rows) {
  std::string md;
  for (std::size_t s = 0; s < spec.campaign.strategies.size(); ++s) {
    md += "### " + control::strategy_name(spec.campaign.strategies[s]) +
          "\n\n| direction [deg] | at the campaign timing [N s] | the same in [m/s] and DCM offset [m] |";
    md += spec.samples_phases() ? " min | median | max over the phases [N s] |\n| --- | --- | --- | --- | --- | --- |\n"
                                : "\n| --- | --- | --- |\n";
    for (std::size_t d = 0; d < spec.directions.size(); ++d) {
      const DirectionSummary sum = summarize(spec, rows, s, d);
      std::vector<std::string> cells{io::round_trip_text(spec.directions[d]), bracket_text(sum.campaign->result),
                                     converted_text(spec, sum.campaign->result)};
      if (spec.samples_phases())
        cells.insert(cells.end(), {io::round_trip_text(sum.min), io::round_trip_text(sum.median),
                                   io::round_trip_text(sum.max) + " (" + std::to_string(sum.phases) + ")"});
      for (const std::string& cell : cells) md.append("| ").append(cell).append(" ");
      md += "|\n";
    }
    md += "\n";
  }
  return md;
}

void write_max_push_results(const fs::path& out, const MaxPushSpec& spec, const std::vector<SearchRow>& rows) {
  io::write_file_atomically(out / "max_push.csv", csv_rows(spec, rows));
  io::write_file_atomically(out / "max_push_summary.csv", summary_csv(spec, rows));
  io::write_file_atomically(out / "max_push.svg", io::render_polar_svg(polar_plot(spec, rows)));
  std::size_t episodes = 0;
  for (const SearchRow& row : rows) episodes += row.result.episodes;
  const episode::Push& push = *spec.campaign.base.push;
  std::string report =
      "# Max-push report\n\nThe largest recoverable push impulse per strategy and direction (heading frame: 0 forward, 90 left, "
      "180 backward, 270 right): " +
      std::to_string(rows.size()) + " searches, " + std::to_string(episodes) + " episodes on " +
      std::string(sim::engine_name(spec.campaign.base.engine)) + ". Push on " + push.link + " for " +
      io::round_trip_text(push.force.duration) + " s at the campaign timing " + timing_text(spec.timings.front().at) +
      "; " + phase_sample_text(spec) +
      ".\n\n"
      "Bisection between " +
      io::round_trip_text(spec.range.min) + " and " + io::round_trip_text(spec.range.max) + " N s to a tolerance of " +
      io::round_trip_text(spec.range.tolerance) +
      " N s: `a / b` = the largest recovered / the smallest falling impulse found (b - a <= tolerance), "
      "`>= max` = recovered at the top of the range, `< min` = fell at its bottom (counted as 0). Recovery need not be "
      "monotonic in the impulse: a bisection finds one transition, not necessarily the highest.\n\n" +
      max_push_markdown(spec, rows) + robot_scale_text(spec) + "![max_push.svg](max_push.svg)\n";
  io::write_file_atomically(out / "report.md", report);
}

}  // namespace dcmstress::maxpush
