#include "dcmstress/campaign/campaign_output.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <system_error>

#include <nlohmann/json.hpp>

#include "dcmstress/campaign/campaign_plan.hpp"
#include "dcmstress/campaign/episode_journal.hpp"
#include "dcmstress/campaign/indicator_table.hpp"
#include "dcmstress/campaign/paired_comparison.hpp"
#include "dcmstress/campaign/push_columns.hpp"
#include "dcmstress/campaign/rate_plot.hpp"
#include "dcmstress/campaign/recovery_table.hpp"
#include "dcmstress/control/strategy.hpp"
#include "dcmstress/control/whole_body_kind.hpp"
#include "dcmstress/episode/episode_output.hpp"
#include "dcmstress/episode/episode_toml.hpp"
#include "dcmstress/executor/line_journal.hpp"
#include "dcmstress/executor/manifest.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/io/csv_fields.hpp"
#include "dcmstress/io/external_sort.hpp"
#include "dcmstress/io/file_writer.hpp"
#include "dcmstress/io/input_limits.hpp"
#include "dcmstress/io/line_reader.hpp"
#include "dcmstress/io/svg_heat_map.hpp"
#include "dcmstress/io/svg_line_plot.hpp"
#include "dcmstress/io/text_file.hpp"
#include "dcmstress/sim/engine_kind.hpp"

namespace dcmstress::campaign {
namespace {

namespace fs = std::filesystem;

/// The index a journal row starts with (rows of checked journals start with one).
std::size_t row_index(std::string_view row) {
  return io::parse_number<std::size_t>(row.substr(0, row.find(','))).value_or(0);
}

std::string file_name_of(const control::Strategy& strategy) {
  std::string name = control::strategy_name(strategy);
  std::replace(name.begin(), name.end(), '/', '_');
  return name;
}

nlohmann::json source_json(const Parameter& p) {
  if (p.is_list()) {
    nlohmann::json values = nlohmann::json::array();
    for (double v : p.values()) values.push_back(p.labels.empty() ? nlohmann::json(v) : nlohmann::json(p.format(v)));
    return {{"values", values}};
  }
  if (const auto* u = std::get_if<Uniform>(&p.source))
    return {{"distribution", "uniform"}, {"min", u->min}, {"max", u->max}};
  const Normal& n = std::get<Normal>(p.source);
  return {{"distribution", "normal"}, {"mean", n.mean}, {"sd", n.sd}, {"min", n.min}, {"max", n.max}};
}

nlohmann::json strategy_totals(const CampaignSpec& spec, const RecoveryTable& table) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t s = 0; s < spec.strategies.size(); ++s) {
    const RecoveryCell& t = table.totals[s];
    const auto [lo, hi] = wilson_interval(t.recovered, t.n);
    out.push_back({{"strategy", control::strategy_name(spec.strategies[s])},
                   {"n", t.n},
                   {"recovered", t.recovered},
                   {"fell", t.n - t.recovered},
                   {"errors", t.errors},
                   {"rate", t.rate()},
                   {"ci_low", lo},
                   {"ci_high", hi}});
  }
  return out;
}

std::string tick_text(const Bin& bin) {
  if (std::isinf(bin.low)) return "all";
  if (bin.low == bin.high) return io::round_trip_text(bin.low);
  return io::round_trip_text(bin.low) + "-" + io::round_trip_text(bin.high);
}

io::HeatMap heat_map(const CampaignSpec& spec, const RecoveryTable& table, std::string title) {
  io::HeatMap m;
  m.title = std::move(title);
  m.x_label = spec.x.parameter;
  m.y_label = spec.y.parameter;
  for (const Bin& b : table.x_bins) m.x_ticks.push_back(tick_text(b));
  for (const Bin& b : table.y_bins) m.y_ticks.push_back(tick_text(b));
  return m;
}

std::vector<std::vector<double>> rates(const RecoveryTable& table, std::size_t strategy) {
  std::vector<std::vector<double>> v(table.x_bins.size(), std::vector<double>(table.y_bins.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = 0; j < v[i].size(); ++j) {
      const RecoveryCell& c = table.cells[strategy][i][j];
      v[i][j] = c.n ? c.rate() : std::numeric_limits<double>::quiet_NaN();
    }
  return v;
}

/// campaign.json without its push_units: the whole of it before they were recorded.
nlohmann::json legacy_campaign_json(const CampaignSpec& spec) {
  const episode::EpisodeSpec& b = spec.base;
  nlohmann::json j;
  j["robot"] = b.robot.string();
  j["engine"] = sim::engine_name(b.engine);
  if (b.controller) j["controller"] = control::to_string(*b.controller);  // only when the campaign sets one
  for (const control::Strategy& s : spec.strategies) j["strategies"].push_back(control::strategy_name(s));
  for (const Comparison& c : spec.compare)
    j["compare"].push_back(
        {control::strategy_name(spec.strategies[c.a]), control::strategy_name(spec.strategies[c.b])});
  j["seed"] = spec.seed;
  j["samples"] = spec.samples;
  j["episodes"] = episode_count(spec);
  j["stand_time"] = b.stand_time;
  j["gait"] = episode::gait_json(b);
  for (const Parameter& p : spec.parameters)  // a gait parameter is under "parameters" only
    if (p.target == ParameterTarget::Gait)
      j["gait"].erase(p.gait == episode::GaitNumber::TurnDeg ? "turn_rad" : p.name.substr(p.name.find('.') + 1));
  j["termination"] = {{"settle_time", b.termination.settle_time},
                      {"walk_to_end", b.termination.walk_to_end},
                      {"dcm_error_bound", b.termination.dcm_error_bound},
                      {"max_time", b.termination.max_time}};
  if (b.push) {
    const Eigen::Vector3d& p = b.push->force.point;
    j["push"] = {{"link", b.push->link}, {"point", {p.x(), p.y(), p.z()}}};
  }
  if (b.swing_disturbance) {
    const Eigen::Vector3d& p = b.swing_disturbance->force.point;
    j["swing_disturbance"] = {{"point", b.swing_disturbance->at_sole ? nlohmann::json("sole centre")
                                                                     : nlohmann::json({p.x(), p.y(), p.z()})}};
  }
  if (spec.world_tables) {  // every key of the four tables; a world parameter is under "parameters" only
    const nlohmann::json world = episode::world_json(b);
    for (const std::string_view name : episode::kWorldTables) j[std::string(name)] = world[std::string(name)];
    for (const Parameter& p : spec.parameters)
      if (p.target == ParameterTarget::World) {
        const std::size_t dot = p.name.find('.');
        j[p.name.substr(0, dot)].erase(p.name.substr(dot + 1));
      }
  }
  for (const Parameter& p : spec.parameters) j["parameters"][p.name] = source_json(p);
  j["table"] = {{"x", spec.x.parameter}, {"x_edges", spec.x.edges}, {"y", spec.y.parameter}, {"y_edges", spec.y.edges}};
  if (!spec.indicators.empty()) j["table"]["indicators"] = spec.indicators;
  if (spec.plot != TablePlot::HeatMaps) j["table"]["plot"] = to_string(spec.plot);
  return j;
}

/// A folder that --resume continues, written before campaign.json recorded the push units: campaign.json
/// gets them (journal.csv is converted when it is opened). Under the folder's lock, taken here for the change.
void upgrade_legacy_folder(const fs::path& out, const CampaignSpec& spec, executor::ExistingResults mode) {
  std::error_code ec;
  const fs::path file = out / "campaign.json";
  if (mode != executor::ExistingResults::Resume || !push_size_column(spec) || !fs::is_regular_file(file, ec)) return;
  const io::OutputLock lock(out);
  if (io::read_text_file(file) == legacy_campaign_json(spec).dump(2) + "\n")
    io::write_file_atomically(file, resolved_campaign_json(spec));
}

/// summary.json's push_units: the unit the campaign gives the push in and the robot's conversions.
nlohmann::json push_units_json(const CampaignSpec& spec) {
  const PushScale& scale = require_push_scale(spec);
  return {{"unit", to_string(spec.push_unit)},
          {"mass", scale.mass},
          {"b", scale.b},
          {"delta_v_per_impulse", scale.from_impulse(PushUnit::DeltaV, 1.0)},
          {"dcm_offset_per_impulse", scale.from_impulse(PushUnit::DcmOffset, 1.0)}};
}

/// report.md's line on the push's units, "" without a push size.
std::string push_units_markdown(const CampaignSpec& spec) {
  if (!push_size_column(spec)) return {};
  const PushScale& scale = require_push_scale(spec);
  return "Push sizes are given as " + push_column_name(spec.push_unit) + " [" + unit_symbol(spec.push_unit) +
         "]; for " + spec.base.robot.string() + " (mass " + io::fixed_text(scale.mass, 3) + " kg, b " +
         io::fixed_text(scale.b, 4) + " s) an impulse of 1 N s is a CoM velocity change of " +
         push_text(scale.from_impulse(PushUnit::DeltaV, 1.0)) + " m/s and a DCM offset of " +
         push_text(scale.from_impulse(PushUnit::DcmOffset, 1.0)) +
         " m. The tables' bins of the push also give it in the other two units.\n\n";
}

}  // namespace

std::string resolved_campaign_json(const CampaignSpec& spec) {
  nlohmann::json j = legacy_campaign_json(spec);
  if (push_size_column(spec)) {
    const PushScale& scale = require_push_scale(spec);
    j["push_units"] = {{"unit", to_string(spec.push_unit)}, {"mass", scale.mass}, {"b", scale.b}};
  }
  return j.dump(2) + "\n";
}

std::optional<PushScale> recorded_push_scale(const fs::path& folder) {
  const fs::path file = folder / "campaign.json";
  const nlohmann::json j = nlohmann::json::parse(io::read_text_file(file), nullptr, false);
  const auto units = j.is_object() ? j.find("push_units") : j.end();
  if (!j.is_object() || units == j.end()) return std::nullopt;
  const auto number = [&](const char* key) {
    const auto it = units->is_object() ? units->find(key) : units->end();
    if (it == units->end() || !it->is_number() || !(it->get<double>() > 0.0))
      throw InputError(file.string() + ": push_units." + key + ": expected a number > 0");
    return it->get<double>();
  };
  return PushScale{number("mass"), number("b")};
}

const executor::ResultFiles& result_files() {
  static const executor::ResultFiles files{
      {"campaign.toml", "campaign.json", "manifest.json", "journal.csv", "episodes.csv", "recovery.csv",
       "indicators.csv", "summary.json", "report.md", "max_push_journal.csv", "max_push.csv", "max_push_summary.csv",
       "max_push.svg", "curve_journal.csv", "curves.csv", "curve_ratios.csv", "curve_summary.json"},
      {"recovery_", "difference_", "curve", "rate_"}};
  return files;
}

sim::EngineKind recorded_engine(const fs::path& folder) {
  const fs::path file = folder / "campaign.json";
  const nlohmann::json j = nlohmann::json::parse(io::read_text_file(file), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(file.string() + ": not a campaign.json (not a JSON object)");
  const auto it = j.find("engine");
  if (it == j.end()) return sim::EngineKind::kBullet;
  if (!it->is_string()) throw InputError(file.string() + ": engine: expected a string");
  return episode::parse_engine(it->get<std::string>(), file.string() + ": engine");
}

void require_resume_engine(const fs::path& out, sim::EngineKind engine, executor::ExistingResults mode) {
  std::error_code ec;
  if (mode != executor::ExistingResults::Resume || !fs::is_regular_file(out / "campaign.json", ec)) return;
  const sim::EngineKind recorded = recorded_engine(out);
  if (recorded == engine) return;
  const std::string name(sim::engine_name(recorded));
  throw InputError("--out " + out.string() + ": its episodes ran on " + name + ", this run would use " +
                   std::string(sim::engine_name(engine)) + " (resume with --engine " + name + ")");
}

io::OutputLock prepare_output_folder(const fs::path& out, const CampaignSpec& spec, const fs::path& campaign_file,
                                     executor::ExistingResults mode) {
  require_resume_engine(out, spec.base.engine, mode);
  upgrade_legacy_folder(out, spec, mode);
  return executor::prepare_output_folder(out, resolved_campaign_json(spec), campaign_file, mode, result_files());
}

void write_manifest(const fs::path& out, const CampaignSpec& spec, const RunInfo& info) {
  nlohmann::json j = executor::manifest_base("dcmstress");
  j.update({{"seed", spec.seed},
            {"engine", sim::engine_name(spec.base.engine)},
            {"command", info.command},
            {"started", info.started},
            {"ended", info.ended},
            {"threads", info.threads},
            {"ranks", info.ranks},
            {"shard", info.shard.text()},
            {"episodes_in_campaign", episode_count(spec)},
            {"episodes_in_shard", info.report.total},
            {"episodes_done", info.report.done},
            {"episodes_run_now", info.report.ran},
            {"interrupted", info.interrupted},
            {"shared_prefix", info.shared_prefix}});
  if (spec.base.controller) j["controller"] = control::to_string(*spec.base.controller);
  io::write_file_atomically(out / "manifest.json", j.dump(2) + "\n");
}

RecoveryTable write_results(const fs::path& out, const CampaignSpec& spec, const std::vector<fs::path>& journals,
                            std::size_t sort_buffer) {
  const std::string header = episodes_csv_header(spec);
  io::ExternalSort rows(out, ".episodes-sort-", sort_buffer,
                        [](std::string_view a, std::string_view b) { return row_index(a) < row_index(b); });
  // Checked journals: only their lines are bounded here, a journal of any size is sorted.
  const io::InputLimits lines{io::LineReader::kAll, io::kJournalLimits.max_line_length};
  for (const fs::path& journal : journals)
    executor::scan_journal(journal, journal_header(journal, spec), "the header is not this campaign's", lines,
                           [&rows](std::string_view row, std::size_t) { rows.add(row); });

  RecoveryTable table = empty_recovery_table(spec);
  PairedCounter pairs(spec, table);
  IndicatorTablesBuilder indicator_values(spec, table, out, sort_buffer);
  std::size_t episodes = 0;
  io::FileWriter csv(out / "episodes.csv", io::FileWriter::Mode::Atomic);
  csv.write(header);
  std::string last;  // the row written last
  std::size_t last_index = 0;
  rows.merge([&](std::string_view row) {
    const EpisodeRecord r = parse_episodes_csv_row(spec, row, "a journal row");
    std::string text = episodes_csv_row(spec, r);
    if (episodes > 0 && r.index == last_index) {
      if (text != last)
        throw InputError("episode " + std::to_string(r.index) + " has two different rows in the journals");
      return;
    }
    csv.write(text);
    count_record(spec, table, r);
    pairs.add(r);
    indicator_values.add(r);
    ++episodes;
    last = std::move(text);
    last_index = r.index;
  });
  csv.commit();

  io::write_file_atomically(out / "recovery.csv", recovery_csv(spec, table));
  const std::vector<IndicatorTable> indicators = indicator_values.finish();
  io::write_file_atomically(out / "indicators.csv", indicators_csv(spec, table, indicators));
  nlohmann::json summary{{"episodes", episodes},
                         {"engine", sim::engine_name(spec.base.engine)},
                         {"table", {{"x", spec.x.parameter}, {"y", spec.y.parameter}}},
                         {"strategies", strategy_totals(spec, table)}};
  const std::vector<PairedComparison> paired = pairs.finish();
  if (!paired.empty()) summary["paired"] = paired_json(spec, table, paired);
  summary["indicators"] = indicators_json(spec, indicators);
  if (push_size_column(spec)) summary["push_units"] = push_units_json(spec);
  io::write_file_atomically(out / "summary.json", summary.dump(2) + "\n");

  std::string report = "# Campaign report\n\n" + std::to_string(episodes) + " episodes on " +
                       std::string(sim::engine_name(spec.base.engine)) + ", seed " + std::to_string(spec.seed) +
                       "; recovery rate [Wilson 95 % interval] (n) per bin of " + spec.y.parameter + " (rows) and " +
                       spec.x.parameter + " (columns); `error` episodes are left out of n.\n\n" +
                       push_units_markdown(spec) + recovery_markdown(spec, table);
  report += paired_markdown(spec, table, paired) + indicators_markdown(spec, table, indicators) + "## Plots\n\n";
  for (std::size_t s = 0; s < spec.strategies.size(); ++s) {
    io::HeatMap m = heat_map(spec, table, "Recovery rate, " + control::strategy_name(spec.strategies[s]));
    m.values = rates(table, s);
    const std::string name = "recovery_" + file_name_of(spec.strategies[s]) + ".svg";
    io::write_file_atomically(out / name, io::render_heatmap_svg(m));
    report += "![" + name + "](" + name + ")\n";
  }
  for (const Comparison& c : comparisons(spec)) {
    io::HeatMap m = heat_map(spec, table,
                             "Recovery rate, " + control::strategy_name(spec.strategies[c.b]) + " minus " +
                                 control::strategy_name(spec.strategies[c.a]));
    m.values = rates(table, c.b);
    const auto base = rates(table, c.a);
    for (std::size_t i = 0; i < m.values.size(); ++i)
      for (std::size_t j = 0; j < m.values[i].size(); ++j) m.values[i][j] -= base[i][j];
    m.min = -1.0;
    m.diverging = true;
    const std::string name =
        "difference_" + file_name_of(spec.strategies[c.b]) + "_minus_" + file_name_of(spec.strategies[c.a]) + ".svg";
    io::write_file_atomically(out / name, io::render_heatmap_svg(m));
    report += "![" + name + "](" + name + ")\n";
  }
  if (spec.plot == TablePlot::Lines) {
    const std::string name = rate_plot_name(spec);
    io::write_file_atomically(out / name, io::render_svg(rate_figure(spec, table)));
    report += "![" + name + "](" + name + ")\n";
  }
  io::write_file_atomically(out / "report.md", report);
  return table;
}

}  // namespace dcmstress::campaign
