#include "dcmstress/episode/episode_tables.hpp"

#include <numbers>

namespace dcmstress::episode {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

void read_gait(io::StrictTomlTable t, EpisodeSpec& spec) {
  control::GaitSpec& g = spec.gait;
  if (t.has("steps")) g.steps = static_cast<int>(t.whole_number("steps", 1, 1000, "steps"));
  if (t.has("step_length")) g.step_length = t.number("step_length", -0.5, 0.5, "m");
  if (t.has("step_lateral")) g.step_lateral = t.number("step_lateral", -0.3, 0.3, "m");
  if (t.has("step_width")) spec.step_width = t.number("step_width", 0.0, 1.0, "m", true);
  if (t.has("turn_deg")) g.turn = kDeg * t.number("turn_deg", -45.0, 45.0, "deg");
  if (t.has("t_ss")) spec.t_ss = t.number("t_ss", 0.1, 5.0, "s");
  if (t.has("t_ds")) spec.t_ds = t.number("t_ds", 0.02, 5.0, "s");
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
