#include "dcmstress/check/push_check.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>

#include "csv_rows.hpp"

namespace dcmstress::check {
namespace {

constexpr double kMaxImpulse = 1e6;  // N s, finite
constexpr std::array<std::string_view, 5> kKeyColumns{"strategy", "direction_deg", "step", "support", "offset"};

/// The columns read from a max_push.csv, by position in its header.
struct Columns {
  std::size_t count = 0;  ///< fields a row has
  std::array<std::size_t, 5> key{};
  std::size_t max_recovered = 0, tolerance = 0;
};

std::optional<Columns> columns_of(const std::string& header) {
  const std::vector<std::string_view> names = io::split_fields(header);
  const auto find = [&](std::string_view name) -> std::optional<std::size_t> {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) return std::nullopt;
    return static_cast<std::size_t>(it - names.begin());
  };
  Columns c;
  c.count = names.size();
  for (std::size_t k = 0; k < kKeyColumns.size(); ++k) {
    const auto at = find(kKeyColumns[k]);
    if (!at) return std::nullopt;
    c.key[k] = *at;
  }
  const auto max_recovered = find("max_recovered"), tolerance = find("tolerance");
  if (!max_recovered || !tolerance) return std::nullopt;
  c.max_recovered = *max_recovered;
  c.tolerance = *tolerance;
  return c;
}

}  // namespace

bool is_max_push_csv(const std::filesystem::path& file) {
  const std::vector<std::string> lines = read_lines(file);
  return !lines.empty() && columns_of(lines[0]).has_value();
}

std::vector<PushRow> read_max_push_csv(const std::filesystem::path& file) {
  const std::vector<std::string> lines = read_lines(file);
  const std::optional<Columns> columns = lines.empty() ? std::nullopt : columns_of(lines[0]);
  if (!columns)
    throw InputError(file.string() +
                     ":1: not a max_push.csv header (it needs the columns strategy, direction_deg, step, support, "
                     "offset, max_recovered and tolerance)");
  std::vector<PushRow> rows;
  std::map<std::string, std::size_t> keys;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::string where = file.string() + ":" + std::to_string(k + 1);
    const std::vector<std::string_view> f = io::split_fields(lines[k]);
    if (f.size() != columns->count)
      throw InputError(where + ": expected " + std::to_string(columns->count) + " columns");
    PushRow row;
    for (const std::size_t c : columns->key) {
      if (!row.key.empty()) row.key += ',';
      row.key += f[c];
    }
    check_unique_key(keys, row.key, k + 1, where);
    row.max_recovered = field_in_range(f[columns->max_recovered], where, "max_recovered", 0.0, kMaxImpulse);
    row.tolerance = field_in_range(f[columns->tolerance], where, "tolerance", 0.0, kMaxImpulse);
    rows.push_back(row);
  }
  return rows;
}

std::vector<CheckOutcome> check_max_pushes(const std::vector<PushRow>& results, const std::vector<PushRow>& baseline,
                                           std::optional<double> push_tolerance) {
  const auto results_by_key = by_key(results);
  std::vector<CheckOutcome> outcomes;
  for (const PushRow& b : baseline) {
    CheckOutcome o;
    o.kind = "max_push";
    o.name = b.key;
    const double allowed = push_tolerance.value_or(std::max(2.0 * b.tolerance, 0.1 * b.max_recovered));
    char text[160];
    const auto it = results_by_key.find(b.key);
    if (it == results_by_key.end()) {
      std::snprintf(text, sizeof text, "missing from the results (baseline max recovered %g N s)", b.max_recovered);
      o.passed = false;
    } else {
      const double r = it->second->max_recovered;
      o.passed = !(r < b.max_recovered - allowed);
      std::snprintf(text, sizeof text, "max recovered %g N s, baseline %g N s, allowed drop %g N s", r, b.max_recovered,
                    allowed);
    }
    o.message = text;
    outcomes.push_back(o);
  }
  return outcomes;
}

}  // namespace dcmstress::check
