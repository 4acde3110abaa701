#include "parameter_toml.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "dcmstress/campaign/parameter_distribution.hpp"

namespace dcmstress::campaign {
namespace {

constexpr std::size_t kMaxListSize = 100000;
/// A truncated normal must keep at least this probability mass, so that redrawing ends quickly.
constexpr double kMinNormalMass = 0.01;

double standard_normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

void require_integers(io::StrictTomlTable& t, const std::string& key, const std::vector<double>& values) {
  for (double v : values)
    if (v != std::floor(v)) t.error(key, "expected whole numbers (a step index), got " + std::to_string(v));
}

std::vector<double> read_grid(io::StrictTomlTable& g, const std::string& key, const Range& r) {
  const double start = g.number("start", r.lower, r.upper, r.unit, r.open_lower);
  const double stop = g.number("stop", r.lower, r.upper, r.unit, r.open_lower);
  const double step = g.number("step", 0.0, r.upper - r.lower, r.unit, true);
  if (stop < start) g.error("stop", "must be >= start");
  const double count = std::floor((stop - start) / step + 1e-9) + 1.0;
  if (count > static_cast<double>(kMaxListSize)) g.error("step", "the grid has more than 100000 values");
  std::vector<double> values;
  for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k)
    values.push_back(start + static_cast<double>(k) * step);
  if (r.integer) require_integers(g, key, values);
  return values;
}

ParameterSource read_distribution(io::StrictTomlTable& d, const Range& r) {
  const std::string kind = d.string("distribution");
  if (kind == "uniform") {
    if (d.has("mean") || d.has("sd"))
      d.error(d.has("mean") ? "mean" : "sd", "not a key of a uniform distribution (allowed: min, max)");
    Uniform u{d.number("min", r.lower, r.upper, r.unit, r.open_lower),
              d.number("max", r.lower, r.upper, r.unit, r.open_lower)};
    if (u.max < u.min) d.error("max", "must be >= min");
    if (r.integer && (u.min != std::floor(u.min) || u.max != std::floor(u.max)))
      d.error("min", "the bounds of a step index must be whole numbers");
    return u;
  }
  if (kind == "normal") {
    if (r.integer) d.error("distribution", "a step index takes a list, a grid or a uniform distribution (not normal)");
    Normal n{d.number("mean", r.lower, r.upper, r.unit, r.open_lower),
             d.number("sd", 0.0, r.upper - r.lower, r.unit, true),
             d.number("min", r.lower, r.upper, r.unit, r.open_lower),
             d.number("max", r.lower, r.upper, r.unit, r.open_lower)};
    if (n.max <= n.min) d.error("max", "must be > min");
    const double mass = standard_normal_cdf((n.max - n.mean) / n.sd) - standard_normal_cdf((n.min - n.mean) / n.sd);
    if (mass < kMinNormalMass)
      d.error("min", "[min, max] holds less than 1 % of the normal's probability: move the bounds towards the mean");
    return n;
  }
  d.error("distribution", "'" + kind + "' is not a distribution (allowed: uniform, normal)");
}

}  // namespace

bool varies(const io::StrictTomlTable& t, std::string_view key) {
  const toml::node_type type = t.type(key);
  return type == toml::node_type::array || type == toml::node_type::table;
}

ParameterSource read_source(io::StrictTomlTable& t, const std::string& key, const Range& r) {
  switch (t.type(key)) {
    case toml::node_type::array: {
      std::vector<double> values = t.numbers(key, 1, r.lower, r.upper, r.unit, r.open_lower);
      if (values.size() > kMaxListSize) t.error(key, "more than 100000 values");
      if (r.integer) require_integers(t, key, values);
      return values;
    }
    case toml::node_type::table: {
      io::StrictTomlTable sub = t.table(key, {"start", "stop", "step", "distribution", "min", "max", "mean", "sd"});
      if (sub.has("distribution")) {
        for (const char* k : {"start", "stop", "step"})
          if (sub.has(k)) sub.error(k, "a table is either a grid {start, stop, step} or a distribution, not both");
        return read_distribution(sub, r);
      }
      for (const char* k : {"min", "max", "mean", "sd"})
        if (sub.has(k)) sub.error(k, "only in a distribution (add distribution = \"uniform\" or \"normal\")");
      return read_grid(sub, key, r);
    }
    default: {
      const double v = t.number(key, r.lower, r.upper, r.unit, r.open_lower);
      if (r.integer) require_integers(t, key, {v});
      return std::vector<double>{v};
    }
  }
}

ParameterSource read_parameter_distribution(io::StrictTomlTable& t, const std::string& key, double lower, double upper,
                                            const char* unit, bool open_lower) {
  if (t.type(key) != toml::node_type::table)
    t.error(key, "expected a distribution { distribution = \"uniform\", min, max } or { distribution = \"normal\", "
                 "mean, sd, min, max }");
  io::StrictTomlTable d = t.table(key, {"distribution", "min", "max", "mean", "sd"});
  return read_distribution(d, Range{lower, upper, unit, open_lower});
}

std::pair<double, double> span(const Parameter& p) {
  if (p.is_list())
    return {*std::min_element(p.values().begin(), p.values().end()),
            *std::max_element(p.values().begin(), p.values().end())};
  if (const auto* u = std::get_if<Uniform>(&p.source)) return {u->min, u->max};
  const Normal& n = std::get<Normal>(p.source);
  return {n.min, n.max};
}

}  // namespace dcmstress::campaign
