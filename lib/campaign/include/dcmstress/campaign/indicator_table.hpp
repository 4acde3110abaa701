#pragma once
/// @file
/// The indicators of a campaign's episodes aggregated per strategy, and per
/// bin of the recovery table for those [table] indicators names: the median
/// and the quartiles over the episodes that have a value (outcome error left
/// out, like in the rates). Quantiles interpolate linearly between the
/// order statistics (the default of numpy and pandas): q(p) = x[h] +
/// (h - floor h)(x[h + 1] - x[h]) at h = (n - 1) p, x sorted, 0-based.

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/campaign/episode_record.hpp"
#include "dcmstress/campaign/recovery_table.hpp"
#include "dcmstress/io/external_sort.hpp"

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
/// campaign's [table] names; every value in memory: the reference the tests
/// check IndicatorTablesBuilder, which write_results uses, against.
std::vector<IndicatorTable> indicator_tables(const CampaignSpec& spec, const RecoveryTable& table,
                                             std::span<const EpisodeRecord> records);

/// The same tables in memory that does not grow with the episodes: every
/// value goes, as a short line (group, order-preserving bits of the value),
/// through an external sort (io/external_sort.hpp) in `folder`, and the
/// quartiles are read off each group's sorted values, whose counts are kept.
/// The quartiles equal those of `quartiles` on the same values (for zeros of
/// both signs in one group, -0 sorts before 0 here, and std::sort keeps no order).
class IndicatorTablesBuilder {
 public:
  /// `spec` and `table` (its bins) must outlive the builder; values are
  /// sorted in at most `buffer_bytes` of memory.
  IndicatorTablesBuilder(const CampaignSpec& spec, const RecoveryTable& table, std::filesystem::path folder,
                         std::size_t buffer_bytes);
  /// A record's values (any order; an `error` one adds none).
  void add(const EpisodeRecord& record);
  /// The tables, as indicator_tables gives them for the records added.
  std::vector<IndicatorTable> finish();

 private:
  std::size_t group(std::size_t indicator, std::size_t strategy, std::size_t cell) const;
  void add_value(std::size_t group, double value);

  const CampaignSpec& spec_;
  const RecoveryTable& table_;
  std::size_t cells_;                ///< per strategy and indicator: the total, then x bins x y bins
  std::vector<std::size_t> counts_;  ///< values per group
  io::ExternalSort sort_;
};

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
