#pragma once
/// @file
/// The nuisance draws of a recovery-curve search ([max_push.nuisance], only
/// with method = "curve"): campaign parameters other than the searched impulse
/// and the push timing, each drawn anew for every trial from a uniform or a
/// truncated normal distribution written as in campaign files:
///   push.direction_deg  deg added to the search's direction, [-180, 180]
///   push.duration       s, (0, 5], replaces [push] duration
///   gait.<key>          step_length, step_lateral, turn_deg, t_ss, t_ds in
///                       their [gait] ranges, replacing the campaign's value
/// (the push offset's nuisance is max_push.offset_jitter). The value of
/// nuisance `name` in trial k of search i is drawn from its own counter-based
/// stream, CounterRandom(mix(seed xor FNV-1a(name)), i x 2^32 + k): a pure
/// function of (seed, i, k, name), so adding or removing a nuisance changes
/// neither the others' draws nor the offset jitter's (stream (seed, i)).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/episode/episode_spec.hpp"
#include "dcmstress/episode/episode_tables.hpp"
#include "dcmstress/io/strict_toml_table.hpp"

namespace dcmstress::maxpush {

struct Nuisance {
  std::string name;  ///< "push.direction_deg", "push.duration" or "gait.<key>": its column in curve_journal.csv
  campaign::ParameterTarget target = campaign::ParameterTarget::Duration;  ///< DirectionDeg, Duration or Gait
  episode::GaitNumber gait = episode::GaitNumber::StepLength;              ///< of target Gait
  campaign::ParameterSource source;                                        ///< a campaign::Uniform or campaign::Normal
  std::string unit;                                                        ///< of its values, for reports
  std::string where;  ///< "file:line: max_push.nuisance.<name>", for the checks after parsing
};

/// The nuisances of [max_push.nuisance] in column order: push.direction_deg,
/// push.duration, then the gait numbers in episode::kGaitNumbers order.
/// `raw` is the TOML of [max_push] (`max_push`), `file` names it.
/// @throws dcmstress::InputError naming the file, the line and the key; a
///   campaign parameter that cannot be a nuisance is refused with the reason.
std::vector<Nuisance> read_nuisances(io::StrictTomlTable& max_push, const toml::table& raw,
                                     const std::filesystem::path& file);

/// The lowest and the highest value a nuisance can take.
std::pair<double, double> nuisance_bounds(const Nuisance& nuisance);

/// The value of `nuisance` in trial `trial` of search `index` of a campaign seeded `seed`.
double draw_nuisance(const Nuisance& nuisance, std::uint64_t seed, std::size_t index, std::size_t trial);

/// Sets a drawn value on an episode (a direction is added to the episode's).
void apply_nuisance(episode::EpisodeSpec& episode, const Nuisance& nuisance, double value);

/// The distribution in words, e.g. "push.duration uniform on [0.08, 0.12] s".
std::string nuisance_text(const Nuisance& nuisance);

}  // namespace dcmstress::maxpush
