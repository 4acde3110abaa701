#pragma once
/// @file
/// The indicators of a campaign's episodes aggregated per strategy, and per
/// bin of the recovery table for those [table] indicators names: the median
/// and the quartiles over the episodes that have a value (outcome error left
/// out, like in the rates). Quantiles interpolate linearly between the
/// order statistics (the default of numpy and pandas): q(p) = x[h] +
/// (h - floor h)(x[h + 1] - x[h]) at h = (n - 1) p, x sorted, 0-based.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/campaign/episode_record.hpp"
#include "dcmstress/campaign/recovery_table.hpp"

namespace dcmstress::campaign {

struct Quartiles {
  std::size_t n = 0;  ///< episodes with a value; the quantiles are 0 when n is 0
  double q1 = 0.0, median = 0.0, q3 = 0.0;
};

/// The quartiles of values (any order; n = 0 when empty).
Quartiles quartiles(std::vector<double> values);

struct IndicatorTable {
  const Indicator* indicator = nullptr;
  std::vector<Quartiles> totals;  ///< per strategy
  /// cells[strategy][x][y], over the bins of the recovery table; empty when
  /// the indicator is not one of the campaign's [table] indicators.
  std::vector<std::vector<std::vector<Quartiles>>> cells;
};

/// One table per indicator (indicators() order); per bin for those the
/// campaign's [table] names.
std::vector<IndicatorTable> indicator_tables(const CampaignSpec& spec, const RecoveryTable& table,
                                             std::span<const EpisodeRecord> records);

/// indicators.csv: indicator, strategy, x and y bins (low, high; empty for the
/// strategy's total), n, q1, median, q3.
std::string indicators_csv(const CampaignSpec& spec, const RecoveryTable& table,
                           std::span<const IndicatorTable> tables);

/// summary.json's "indicators": per strategy, each indicator's n, q1, median, q3.
nlohmann::json indicators_json(const CampaignSpec& spec, std::span<const IndicatorTable> tables);

/// report.md's indicator section: the totals, then a table per binned indicator.
std::string indicators_markdown(const CampaignSpec& spec, const RecoveryTable& table,
                                std::span<const IndicatorTable> tables);

}  // namespace dcmstress::campaign
