#pragma once
/// @file
/// Internal to lib/campaign: the [gait] and [termination] tables, shared by
/// episode files and campaign files (same keys, units and ranges).

#include "dcmstress/campaign/episode_spec.hpp"
#include "strict_toml_table.hpp"

namespace dcmstress::campaign {

inline const StrictTomlTable::Keys kGaitKeys = {"steps", "step_length", "step_lateral", "step_width",
                                                    "turn_deg",  "t_ss",   "t_ds",          "swing_apex"};
inline const StrictTomlTable::Keys kTerminationKeys = {"settle_time", "walk_to_end", "dcm_error_bound", "hold_time",
                                                           "max_time"};

/// Reads the keys of [gait] present in `t` into `spec` (gait, t_ss, t_ds, swing_apex).
void read_gait(StrictTomlTable t, EpisodeSpec& spec);
/// Reads the keys of [termination] present in `t`.
void read_termination(StrictTomlTable t, Termination& termination);

}  // namespace dcmstress::campaign
