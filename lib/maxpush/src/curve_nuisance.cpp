#include "dcmstress/maxpush/curve_nuisance.hpp"

#include <initializer_list>
#include <span>
#include <string_view>
#include <variant>

#include "dcmstress/campaign/counter_random.hpp"
#include "dcmstress/campaign/parameter_distribution.hpp"
#include "dcmstress/io/csv_fields.hpp"

namespace dcmstress::maxpush {
namespace {

namespace fs = std::filesystem;

/// A key of [push] that is a campaign parameter but no nuisance, and why.
struct Refusal {
  std::string_view key;
  const char* why;
};

constexpr Refusal kPushRefusals[] = {
    {"impulse", "max-push searches the impulse: it cannot be a nuisance"},
    {"step", "the push timing is the search's ([push] and the phase sample), not a nuisance"},
    {"phase", "the push timing is the search's ([push] and the phase sample), not a nuisance"},
    {"offset", "the push offset's nuisance is max_push.offset_jitter (s, uniform within -+ it)"},
    {"fraction", "the push offset's nuisance is max_push.offset_jitter (s, uniform within -+ it)"},
};

constexpr double kMaxDeviationDeg = 180.0;  // deg, either way of the search's direction
constexpr double kMaxDuration = 5.0;        // s, as [push] duration

/// FNV-1a, 64 bits: the key of a nuisance's streams.
std::uint64_t name_key(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : name) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return h;
}

/// The keys of a table, for a StrictTomlTable that only words messages about them.
std::vector<std::string_view> keys_of(const toml::table& t) {
  std::vector<std::string_view> keys;
  for (const auto& entry : t) keys.push_back(entry.first.str());
  return keys;
}

/// The group `key` of [max_push.nuisance] with its allowed keys, after refusing the parameters that cannot be drawn.
io::StrictTomlTable group(io::StrictTomlTable& nuisance, const toml::table& raw, const fs::path& file,
                          std::string_view key, std::span<const Refusal> refusals,
                          std::initializer_list<std::string_view> allowed) {
  std::string name(key);
  name.append(".").append(*allowed.begin());
  if (nuisance.type(key) != toml::node_type::table)
    nuisance.error(key, "expected a table of distributions, e.g. " + name +
                            " = { distribution = \"uniform\", min = ..., max = ... }");
  const toml::table& t = *raw.get_as<toml::table>(key);
  std::string prefix = "max_push.nuisance.";
  prefix.append(key).append(".");
  const io::StrictTomlTable any(t, file, prefix, keys_of(t));
  for (const Refusal& r : refusals)
    if (any.has(r.key)) any.error(r.key, r.why);
  return nuisance.table(key, allowed);
}

Nuisance make(io::StrictTomlTable& t, std::string_view group, std::string_view key, campaign::ParameterTarget target,
              double lower, double upper, const char* unit, bool open_lower) {
  Nuisance n;
  n.name.append(group).append(".").append(key);
  n.target = target;
  n.source = campaign::read_parameter_distribution(t, std::string(key), lower, upper, unit, open_lower);
  n.unit = unit;
  n.where = t.where(key);
  return n;
}

}  // namespace

std::vector<Nuisance> read_nuisances(io::StrictTomlTable& max_push, const toml::table& raw, const fs::path& file) {
  if (const toml::table* quoted = raw.get_as<toml::table>("nuisance")) {
    const io::StrictTomlTable any(*quoted, file, "max_push.nuisance.", keys_of(*quoted));
    for (const std::string_view key : keys_of(*quoted))
      if (key.find('.') != std::string_view::npos)
        any.error(key, "a quoted name: write it unquoted (push.duration = { ... }, a dotted key) or as a key of "
                       "[max_push.nuisance.push] or [max_push.nuisance.gait]");
  }
  io::StrictTomlTable nuisance = max_push.table("nuisance", {"push", "gait"});
  const toml::table& raw_nuisance = *raw.get_as<toml::table>("nuisance");
  std::vector<Nuisance> out;
  if (nuisance.has("push")) {
    io::StrictTomlTable push =
        group(nuisance, raw_nuisance, file, "push", kPushRefusals, {"direction_deg", "duration"});
    if (push.has("direction_deg"))
      out.push_back(make(push, "push", "direction_deg", campaign::ParameterTarget::DirectionDeg, -kMaxDeviationDeg,
                         kMaxDeviationDeg, "deg", false));
    if (push.has("duration"))
      out.push_back(make(push, "push", "duration", campaign::ParameterTarget::Duration, 0.0, kMaxDuration, "s", true));
  }
  if (nuisance.has("gait")) {
    io::StrictTomlTable gait =
        group(nuisance, raw_nuisance, file, "gait", {},
              {episode::kGaitNumbers[0].key, episode::kGaitNumbers[1].key, episode::kGaitNumbers[2].key,
               episode::kGaitNumbers[3].key, episode::kGaitNumbers[4].key});
    for (const episode::GaitNumberKey& g : episode::kGaitNumbers) {
      if (!gait.has(g.key)) continue;
      out.push_back(make(gait, "gait", g.key, campaign::ParameterTarget::Gait, g.lower, g.upper, g.unit, false));
      out.back().gait = g.number;
    }
  }
  return out;
}

std::pair<double, double> nuisance_bounds(const Nuisance& n) {
  if (const auto* u = std::get_if<campaign::Uniform>(&n.source)) return {u->min, u->max};
  const campaign::Normal& normal = std::get<campaign::Normal>(n.source);
  return {normal.min, normal.max};
}

double draw_nuisance(const Nuisance& n, std::uint64_t seed, std::size_t index, std::size_t trial) {
  campaign::CounterRandom random(campaign::splitmix64_mix(seed ^ name_key(n.name)),
                                 (static_cast<std::uint64_t>(index) << 32) | static_cast<std::uint64_t>(trial));
  return campaign::draw_value(n.source, false, random);
}

void apply_nuisance(episode::EpisodeSpec& episode, const Nuisance& n, double value) {
  switch (n.target) {
    case campaign::ParameterTarget::DirectionDeg: episode.push->force.direction_deg += value; break;
    case campaign::ParameterTarget::Duration: episode.push->force.duration = value; break;
    case campaign::ParameterTarget::Gait: episode::set_gait_number(episode, n.gait, value); break;
    default: break;  // read_nuisances makes no other
  }
}

std::string nuisance_text(const Nuisance& n) {
  std::string text = n.name + (n.target == campaign::ParameterTarget::DirectionDeg ? " (added to the direction)" : "");
  const auto [lo, hi] = nuisance_bounds(n);
  std::string range(1, '[');
  range += io::round_trip_text(lo) + ", " + io::round_trip_text(hi) + "] " + n.unit;
  if (const auto* normal = std::get_if<campaign::Normal>(&n.source))
    return text + " normal (mean " + io::round_trip_text(normal->mean) + ", sd " + io::round_trip_text(normal->sd) +
           ") within " + range;
  return text + " uniform on " + range;
}

}  // namespace dcmstress::maxpush
