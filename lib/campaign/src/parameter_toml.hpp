#pragma once
/// @file
/// The four forms of a campaign parameter in a TOML table: a value, a list, a
/// grid {start, stop, step} (stop included) or a distribution {distribution =
/// "uniform"|"normal", ...}, each checked against the parameter's range with
/// an InputError naming file, line and key. Shared by the perturbation and the
/// gait parameters of campaign_toml.cpp.

#include <string>
#include <string_view>
#include <utility>

#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/io/strict_toml_table.hpp"

namespace dcmstress::campaign {

/// The allowed values of a parameter.
struct Range {
  double lower, upper;
  const char* unit;
  bool open_lower = false;
  bool integer = false;  ///< whole numbers only (a step index): no normal distribution
};

/// Whether the key holds a list, a grid or a distribution (an array or a table) rather than one value.
bool varies(const io::StrictTomlTable& t, std::string_view key);

/// A fixed number, a list, a grid {start, stop, step} or a distribution {distribution = "uniform"|"normal", ...}.
/// @throws dcmstress::InputError naming the file, the line and the key.
ParameterSource read_source(io::StrictTomlTable& t, const std::string& key, const Range& r);

/// The lowest and highest value a parameter can take.
std::pair<double, double> span(const Parameter& p);

}  // namespace dcmstress::campaign
