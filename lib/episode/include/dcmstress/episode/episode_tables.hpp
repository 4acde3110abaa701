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

/// The numbers of [gait] a campaign may vary (its gait parameters).
enum class GaitNumber { StepLength, StepLateral, TurnDeg, TSs, TDs };

/// A number of [gait]: its key and its allowed range, closed.
struct GaitNumberKey {
  GaitNumber number;
  std::string_view key;
  double lower, upper;
  const char* unit;
};

/// step_length m, step_lateral m, turn_deg deg, t_ss s, t_ds s, in kGaitKeys order.
inline constexpr std::array<GaitNumberKey, 5> kGaitNumbers{{{GaitNumber::StepLength, "step_length", -0.5, 0.5, "m"},
                                                            {GaitNumber::StepLateral, "step_lateral", -0.3, 0.3, "m"},
                                                            {GaitNumber::TurnDeg, "turn_deg", -45.0, 45.0, "deg"},
                                                            {GaitNumber::TSs, "t_ss", 0.1, 5.0, "s"},
                                                            {GaitNumber::TDs, "t_ds", 0.02, 5.0, "s"}}};

/// Sets a number of the gait of `spec` (turn_deg in deg, stored in rad).
void set_gait_number(EpisodeSpec& spec, GaitNumber number, double value) noexcept;

/// Reads the keys of [gait] present in `t` into `spec` (gait, t_ss, t_ds, swing_apex).
/// With `skip_varying`, a key of kGaitNumbers that holds an array or a table
/// is left to the caller (a campaign's list, grid or distribution).
void read_gait(io::StrictTomlTable t, EpisodeSpec& spec, bool skip_varying = false);
/// Reads the keys of [termination] present in `t`.
void read_termination(io::StrictTomlTable t, Termination& termination);

}  // namespace dcmstress::episode
