#pragma once
/// @file
/// The [gait] and [termination] tables, shared by episode files and campaign
/// files (same keys, units and ranges).

#include <array>
#include <string_view>

#include "dcmstress/episode/episode_spec.hpp"
#include "dcmstress/io/strict_toml_table.hpp"

namespace dcmstress::episode {

/// The keys of [gait] and of [termination] (constant-initialized: usable during static initialization).
inline constexpr std::array<std::string_view, 8> kGaitKeys{"steps",    "step_length", "step_lateral", "step_width",
                                                           "turn_deg", "t_ss",        "t_ds",         "swing_apex"};
inline constexpr std::array<std::string_view, 5> kTerminationKeys{"settle_time", "walk_to_end", "dcm_error_bound",
                                                                  "hold_time", "max_time"};

/// Reads the keys of [gait] present in `t` into `spec` (gait, t_ss, t_ds, swing_apex).
void read_gait(io::StrictTomlTable t, EpisodeSpec& spec);
/// Reads the keys of [termination] present in `t`.
void read_termination(io::StrictTomlTable t, Termination& termination);

}  // namespace dcmstress::episode
