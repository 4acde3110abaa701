#include "dcmstress/campaign/baseline_check.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <map>
#include <sstream>

#include "dcmstress/campaign/max_push_output.hpp"
#include "dcmstress/input_error.hpp"
#include "strict_toml_table.hpp"

namespace dcmstress::campaign {
namespace {

constexpr std::size_t kColumns = 12;  // strategy, 4 bin edges, n, recovered, fell, error, rate, ci_low, ci_high

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

template <typename T>
T number(const std::string& text, const std::string& where) {
  T value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size())
    throw InputError(where + ": '" + text + "' is not a number");
  return value;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

constexpr std::size_t kPushColumns = 13;  // max_push_output.hpp

/// The rows by their key.
template <typename Row>
std::map<std::string, const Row*> by_key(const std::vector<Row>& rows) {
  std::map<std::string, const Row*> map;
  for (const Row& r : rows) map[r.key] = &r;
  return map;
}

std::string rate_text(const RateRow& r) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%.3f (%zu of %zu, 95 %% up to %.3f)", r.rate, r.recovered, r.n, r.ci_high);
  return buffer;
}

}  // namespace

std::vector<RateRow> read_recovery_csv(const std::filesystem::path& file, std::string& header) {
  std::istringstream in(read_text_file(file));
  if (!std::getline(in, header) || split(header).size() != kColumns || !header.starts_with("strategy,"))
    throw InputError(file.string() + ":1: not a recovery.csv header");
  std::vector<RateRow> rows;
  std::string line;
  for (std::size_t number_of_line = 2; std::getline(in, line); ++number_of_line) {
    const std::string where = file.string() + ":" + std::to_string(number_of_line);
    const std::vector<std::string> f = split(line);
    if (f.size() != kColumns) throw InputError(where + ": expected " + std::to_string(kColumns) + " columns");
    RateRow r;
    r.key = f[0] + "," + f[1] + "," + f[2] + "," + f[3] + "," + f[4];
    r.n = number<std::size_t>(f[5], where);
    r.recovered = number<std::size_t>(f[6], where);
    if (r.n) {
      r.rate = number<double>(f[9], where);
      r.ci_high = number<double>(f[11], where);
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

bool is_max_push_csv(const std::filesystem::path& file) {
  std::istringstream in(read_text_file(file));
  std::string header;
  return std::getline(in, header) && header + "\n" == max_push_csv_header();
}

std::vector<PushRow> read_max_push_csv(const std::filesystem::path& file) {
  std::istringstream in(read_text_file(file));
  std::string line;
  if (!std::getline(in, line) || line + "\n" != max_push_csv_header())
    throw InputError(file.string() + ":1: not a max_push.csv header");
  std::vector<PushRow> rows;
  for (std::size_t number_of_line = 2; std::getline(in, line); ++number_of_line) {
    const std::string where = file.string() + ":" + std::to_string(number_of_line);
    const std::vector<std::string> f = split(line);
    if (f.size() != kPushColumns) throw InputError(where + ": expected " + std::to_string(kPushColumns) + " columns");
    rows.push_back(PushRow{f[0] + "," + f[1] + "," + f[2] + "," + f[3] + "," + f[4], number<double>(f[7], where),
                           number<double>(f[10], where)});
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
      std::snprintf(text, sizeof text, "max recovered %g N s, baseline %g N s, allowed drop %g N s", r, b.max_recovered, allowed);
    }
    o.message = text;
    outcomes.push_back(o);
  }
  return outcomes;
}

std::string junit_xml(const std::vector<CheckOutcome>& outcomes, const std::string& suite) {
  std::size_t failures = 0;
  for (const CheckOutcome& o : outcomes) failures += !o.passed;
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n<testsuite name=\"" + xml_escape(suite) +
                    "\" tests=\"" + std::to_string(outcomes.size()) + "\" failures=\"" + std::to_string(failures) + "\">\n";
  for (const CheckOutcome& o : outcomes) {
    xml += "  <testcase classname=\"" + xml_escape(o.kind) + "\" name=\"" + xml_escape(o.name) + "\"";
    xml += o.passed ? "><system-out>" + xml_escape(o.message) + "</system-out></testcase>\n"
                    : "><failure message=\"" + xml_escape(o.message) + "\"/></testcase>\n";
  }
  return xml + "</testsuite>\n</testsuites>\n";
}

}  // namespace dcmstress::campaign
