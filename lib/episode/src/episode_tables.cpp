#include "dcmstress/episode/episode_tables.hpp"

#include <numbers>

namespace dcmstress::episode {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

void set_gait_number(EpisodeSpec& spec, GaitNumber number, double value) noexcept {
  switch (number) {
    case GaitNumber::StepLength: spec.gait.step_length = value; break;
    case GaitNumber::StepLateral: spec.gait.step_lateral = value; break;
    case GaitNumber::TurnDeg: spec.gait.turn = kDeg * value; break;
    case GaitNumber::TSs: spec.t_ss = value; break;
    case GaitNumber::TDs: spec.t_ds = value; break;
  }
}

void read_gait(io::StrictTomlTable t, EpisodeSpec& spec, bool skip_varying) {
  if (t.has("steps")) spec.gait.steps = static_cast<int>(t.whole_number("steps", 1, 1000, "steps"));
  for (const GaitNumberKey& n : kGaitNumbers) {
    if (!t.has(n.key)) continue;
    const toml::node_type type = t.type(n.key);
    if (skip_varying && (type == toml::node_type::array || type == toml::node_type::table)) continue;
    set_gait_number(spec, n.number, t.number(n.key, n.lower, n.upper, n.unit));
  }
  if (t.has("step_width")) spec.step_width = t.number("step_width", 0.0, 1.0, "m", true);
  if (t.has("swing_apex")) spec.swing_apex = t.number("swing_apex", 0.0, 0.3, "m");
}

void read_termination(io::StrictTomlTable t, Termination& termination) {
  if (t.has("settle_time")) termination.settle_time = t.number("settle_time", 0.0, 60.0, "s");
  if (t.has("walk_to_end")) termination.walk_to_end = t.boolean("walk_to_end");
  if (t.has("dcm_error_bound")) termination.dcm_error_bound = t.number("dcm_error_bound", 0.0, 1.0, "m", true);
  if (t.has("hold_time")) termination.hold_time = t.number("hold_time", 0.0, 60.0, "s");
  if (t.has("max_time")) termination.max_time = t.number("max_time", 0.0, 3600.0, "s", true);
}

}  // namespace dcmstress::episode
