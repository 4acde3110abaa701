#pragma once
/// @file
/// A distribution of a campaign parameter given outside a campaign's own
/// tables (max-push's nuisance draws): read in the syntax of campaign files
/// ({distribution = "uniform", min, max} or {distribution = "normal", mean,
/// sd, min, max}) and drawn as campaign_plan.hpp draws a case's values.

#include <string>

#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/campaign/counter_random.hpp"
#include "dcmstress/io/strict_toml_table.hpp"

namespace dcmstress::campaign {

/// The distribution at `key` of `t`, each of its numbers in [lower, upper] (`open_lower`: lower excluded);
/// a Uniform or a Normal.
/// @throws dcmstress::InputError naming the file, the line and the key, also when the key holds no distribution.
ParameterSource read_parameter_distribution(io::StrictTomlTable& t, const std::string& key, double lower, double upper,
                                            const char* unit, bool open_lower = false);

/// One value of a Uniform or Normal `source` from `random`: uniform on [min, max) (`integer`: each whole number
/// of [min, max] equally likely), or the normal redrawn until within [min, max].
double draw_value(const ParameterSource& source, bool integer, CounterRandom& random);

}  // namespace dcmstress::campaign
