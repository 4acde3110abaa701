#include "dcmstress/campaign/indicator_table.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "dcmstress/control/strategy.hpp"
#include "dcmstress/io/csv_fields.hpp"

namespace dcmstress::campaign {
namespace {

double quantile(const std::vector<double>& sorted, double p) {
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

bool binned(const CampaignSpec& spec, const Indicator& indicator) {
  return std::find(spec.indicators.begin(), spec.indicators.end(), indicator.name) != spec.indicators.end();
}

std::string edge(double v) { return std::isinf(v) ? std::string() : io::round_trip_text(v); }

std::string csv_numbers(const Quartiles& q) {
  if (q.n == 0) return "0,,,";
  return std::to_string(q.n) + "," + io::round_trip_text(q.q1) + "," + io::round_trip_text(q.median) + "," +
         io::round_trip_text(q.q3);
}

/// "median [q1, q3] (n)" with enough digits for the indicator's size.
std::string markdown_cell(const Quartiles& q) {
  if (q.n == 0) return "-";
  const double size = std::max({std::abs(q.q1), std::abs(q.median), std::abs(q.q3)});
  const int digits = size >= 100.0 ? 0 : size >= 10.0 ? 1 : size >= 1.0 ? 2 : 3;
  return io::fixed_text(q.median, digits) + " [" + io::fixed_text(q.q1, digits) + ", " + io::fixed_text(q.q3, digits) +
         "] (" + std::to_string(q.n) + ")";
}

std::string heading(const Indicator& indicator) {
  return std::string(indicator.name) + (*indicator.unit ? " (" + std::string(indicator.unit) + ")" : std::string());
}

}  // namespace

Quartiles quartiles(std::vector<double> values) {
  Quartiles q;
  q.n = values.size();
  if (values.empty()) return q;
  std::sort(values.begin(), values.end());
  q.q1 = quantile(values, 0.25);
  q.median = quantile(values, 0.5);
  q.q3 = quantile(values, 0.75);
  return q;
}

std::vector<IndicatorTable> indicator_tables(const CampaignSpec& spec, const RecoveryTable& table,
                                             std::span<const EpisodeRecord> records) {
  const std::size_t n_strategies = spec.strategies.size(), nx = table.x_bins.size(), ny = table.y_bins.size();
  std::vector<IndicatorTable> tables;
  for (const Indicator& indicator : indicators()) {
    const bool per_bin = binned(spec, indicator);
    std::vector<std::vector<double>> totals(n_strategies);
    std::vector<std::vector<std::vector<std::vector<double>>>> cells(
        per_bin ? n_strategies : 0,
        std::vector<std::vector<std::vector<double>>>(nx, std::vector<std::vector<double>>(ny)));
    for (const EpisodeRecord& r : records) {
      if (r.outcome == episode::Outcome::Error) continue;
      const std::optional<double> value = indicator.value(r);
      if (!value) continue;
      totals[r.strategy].push_back(*value);
      if (!per_bin) continue;
      if (const auto bin = record_bin(spec, table, r)) cells[r.strategy][bin->first][bin->second].push_back(*value);
    }
    IndicatorTable t;
    t.indicator = &indicator;
    for (std::vector<double>& v : totals) t.totals.push_back(quartiles(std::move(v)));
    for (auto& by_x : cells) {
      auto& out = t.cells.emplace_back();
      for (auto& by_y : by_x) {
        auto& column = out.emplace_back();
        for (std::vector<double>& v : by_y) column.push_back(quartiles(std::move(v)));
      }
    }
    tables.push_back(std::move(t));
  }
  return tables;
}

std::string indicators_csv(const CampaignSpec& spec, const RecoveryTable& table,
                           std::span<const IndicatorTable> tables) {
  const std::string x = spec.x.parameter.empty() ? "x" : spec.x.parameter;
  const std::string y = spec.y.parameter.empty() ? "y" : spec.y.parameter;
  std::string csv = "indicator,strategy," + x + "_low," + x + "_high," + y + "_low," + y + "_high,n,q1,median,q3\n";
  for (const IndicatorTable& t : tables) {
    for (std::size_t s = 0; s < spec.strategies.size(); ++s) {
      const std::string head = std::string(t.indicator->name) + "," + control::strategy_name(spec.strategies[s]) + ",";
      csv += head + ",,,," + csv_numbers(t.totals[s]) + "\n";
      if (t.cells.empty()) continue;
      for (std::size_t i = 0; i < table.x_bins.size(); ++i)
        for (std::size_t j = 0; j < table.y_bins.size(); ++j)
          csv += head + edge(table.x_bins[i].low) + "," + edge(table.x_bins[i].high) + "," + edge(table.y_bins[j].low) +
                 "," + edge(table.y_bins[j].high) + "," + csv_numbers(t.cells[s][i][j]) + "\n";
    }
  }
  return csv;
}

nlohmann::json indicators_json(const CampaignSpec& spec, std::span<const IndicatorTable> tables) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t s = 0; s < spec.strategies.size(); ++s) {
    nlohmann::json by_name = nlohmann::json::object();
    for (const IndicatorTable& t : tables) {
      const Quartiles& q = t.totals[s];
      by_name[t.indicator->name] =
          q.n ? nlohmann::json{{"n", q.n}, {"q1", q.q1}, {"median", q.median}, {"q3", q.q3}} : nlohmann::json{{"n", 0}};
    }
    out.push_back({{"strategy", control::strategy_name(spec.strategies[s])}, {"indicators", by_name}});
  }
  return out;
}

std::string indicators_markdown(const CampaignSpec& spec, const RecoveryTable& table,
                                std::span<const IndicatorTable> tables) {
  std::string md =
      "## Indicators\n\nMedian [quartiles] (episodes with a value) over the episodes that did not end in `error`; "
      "docs/indicators.md defines each one.\n\n| indicator |";
  for (const control::Strategy& s : spec.strategies) md += " " + control::strategy_name(s) + " |";
  md += "\n|---|";
  for (std::size_t s = 0; s < spec.strategies.size(); ++s) md += "---|";
  md += "\n";
  for (const IndicatorTable& t : tables) {
    md += "| " + heading(*t.indicator) + " |";
    for (const Quartiles& q : t.totals) md += " " + markdown_cell(q) + " |";
    md += "\n";
  }
  md += "\n";
  const std::string x = spec.x.parameter.empty() ? "all" : spec.x.parameter;
  const std::string y = spec.y.parameter.empty() ? "all" : spec.y.parameter;
  for (const IndicatorTable& t : tables) {
    if (t.cells.empty()) continue;
    for (std::size_t s = 0; s < spec.strategies.size(); ++s) {
      md += "### " + heading(*t.indicator) + ", " + control::strategy_name(spec.strategies[s]) + "\n\n| " + y + " \\ " +
            x + " |";
      for (std::size_t i = 0; i < table.x_bins.size(); ++i)
        md += " " + bin_text(table.x_bins[i], i + 1 == table.x_bins.size()) + " |";
      md += "\n|---|";
      for (std::size_t i = 0; i < table.x_bins.size(); ++i) md += "---|";
      md += "\n";
      for (std::size_t j = 0; j < table.y_bins.size(); ++j) {
        md += "| " + bin_text(table.y_bins[j], j + 1 == table.y_bins.size()) + " |";
        for (std::size_t i = 0; i < table.x_bins.size(); ++i) md += " " + markdown_cell(t.cells[s][i][j]) + " |";
        md += "\n";
      }
      md += "\n";
    }
  }
  return md;
}

}  // namespace dcmstress::campaign
