#include "dcmstress/check/rate_check.hpp"

#include <cstdio>

#include "csv_rows.hpp"

namespace dcmstress::check {
namespace {

constexpr std::size_t kColumns = 12;  // strategy, 4 bin edges, n, recovered, fell, error, rate, ci_low, ci_high

std::string rate_text(const RateRow& r) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%.3f (%zu of %zu, 95 %% up to %.3f)", r.rate, r.recovered, r.n, r.ci_high);
  return buffer;
}

}  // namespace

std::vector<RateRow> read_recovery_csv(const std::filesystem::path& file, std::string& header) {
  const std::vector<std::string> lines = read_lines(file);
  if (lines.empty() || io::split_fields(lines[0]).size() != kColumns || !lines[0].starts_with("strategy,"))
    throw InputError(file.string() + ":1: not a recovery.csv header");
  header = lines[0];
  std::vector<RateRow> rows;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::string where = file.string() + ":" + std::to_string(k + 1);
    const std::vector<std::string_view> f = io::split_fields(lines[k]);
    if (f.size() != kColumns) throw InputError(where + ": expected " + std::to_string(kColumns) + " columns");
    RateRow r;
    for (std::size_t c = 0; c < 5; ++c) {
      if (c) r.key += ',';
      r.key += f[c];
    }
    r.n = field_number<std::size_t>(f[5], where);
    r.recovered = field_number<std::size_t>(f[6], where);
    if (r.n) {
      r.rate = field_number<double>(f[9], where);
      r.ci_high = field_number<double>(f[11], where);
    }
    rows.push_back(r);
  }
  return rows;
}

std::vector<CheckOutcome> check_rates(const std::vector<RateRow>& results, const std::vector<RateRow>& baseline,
                                      double tolerance) {
  const auto results_by_key = by_key(results);
  std::vector<CheckOutcome> outcomes;
  for (const RateRow& b : baseline) {
    CheckOutcome o;
    o.name = b.key;
    const auto it = results_by_key.find(b.key);
    if (it == results_by_key.end()) {
      o.passed = false;
      o.message = "missing from the results (baseline " + rate_text(b) + ")";
    } else {
      const RateRow& r = *it->second;
      o.passed = b.n == 0 || r.n == 0 ? r.n >= b.n : !(r.rate < b.rate - tolerance && r.ci_high < b.rate);
      o.message = "rate " + rate_text(r) + ", baseline " + rate_text(b);
    }
    outcomes.push_back(o);
  }
  return outcomes;
}

}  // namespace dcmstress::check
