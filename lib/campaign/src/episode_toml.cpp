#include "dcmstress/campaign/episode_toml.hpp"

#include <numbers>

#include "dcmstress/input_error.hpp"
#include "episode_toml_sections.hpp"
#include "strict_toml_table.hpp"

namespace dcmstress::campaign {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

void read_gait(StrictTomlTable t, EpisodeSpec& spec) {
  control::GaitSpec& g = spec.gait;
  if (t.has("steps")) g.steps = static_cast<int>(t.number("steps", 1, 1000, "steps"));
  if (t.has("step_length")) g.step_length = t.number("step_length", -0.5, 0.5, "m");
  if (t.has("step_lateral")) g.step_lateral = t.number("step_lateral", -0.3, 0.3, "m");
  if (t.has("step_width")) spec.step_width = t.number("step_width", 0.0, 1.0, "m", true);
  if (t.has("turn_deg")) g.turn = kDeg * t.number("turn_deg", -45.0, 45.0, "deg");
  if (t.has("t_ss")) spec.t_ss = t.number("t_ss", 0.1, 5.0, "s");
  if (t.has("t_ds")) spec.t_ds = t.number("t_ds", 0.02, 5.0, "s");
  if (t.has("swing_apex")) spec.swing_apex = t.number("swing_apex", 0.0, 0.3, "m");
}

void read_termination(StrictTomlTable t, Termination& termination) {
  if (t.has("settle_time")) termination.settle_time = t.number("settle_time", 0.0, 60.0, "s");
  if (t.has("walk_to_end")) termination.walk_to_end = t.boolean("walk_to_end");
  if (t.has("dcm_error_bound")) termination.dcm_error_bound = t.number("dcm_error_bound", 0.0, 1.0, "m", true);
  if (t.has("hold_time")) termination.hold_time = t.number("hold_time", 0.0, 60.0, "s");
  if (t.has("max_time")) termination.max_time = t.number("max_time", 0.0, 3600.0, "s", true);
}

namespace {

/// Timing, direction, magnitude and duration of a perturbation.
Perturbation read_perturbation(StrictTomlTable& t, bool single_support_only) {
  Perturbation p;
  p.at.step = static_cast<std::size_t>(t.number("step", 0, 10000, "(step index)"));
  p.at.support = single_support_only ? dcm::Support::Single
                                     : (t.has("phase") ? parse_support(t.string("phase"), t.where("phase"))
                                                       : dcm::Support::Single);
  if (t.has("offset")) p.at.offset = t.number("offset", 0.0, 10.0, "s");
  p.direction_deg = t.number("direction_deg", -360.0, 720.0, "deg");
  if (t.has("duration")) p.duration = t.number("duration", 0.0, 5.0, "s", true);
  if (t.has("impulse") == t.has("force")) t.error("impulse", "give exactly one of impulse [N s] and force [N]");
  p.impulse = t.has("impulse") ? t.number("impulse", 0.0, 1e4, "N s", true)
                               : t.number("force", 0.0, 1e5, "N", true) * p.duration;
  if (t.has("point")) p.point = t.vector<3>("point", -2.0, 2.0, "m");
  return p;
}

}  // namespace

dcm::Support parse_support(const std::string& name, const std::string& where) {
  if (name == "SS") return dcm::Support::Single;
  if (name == "DS") return dcm::Support::Double;
  throw InputError(where + ": '" + name + "' is not a phase (allowed: SS, DS)");
}

EpisodeSpec parse_episode_spec(const std::string& toml_text, const std::filesystem::path& file) {
  const toml::table document = parse_toml(toml_text, file);
  StrictTomlTable root(document, file, "",
                       {"robot", "strategy", "stumble_recovery", "stand_time", "gait", "push", "swing_disturbance",
                        "termination"});
  EpisodeSpec spec;
  if (root.has("robot")) spec.robot = root.string("robot");
  if (root.has("strategy")) {
    const std::string name = root.string("strategy");
    const auto stepping = control::stepping_from_name(name);
    if (!stepping) root.error("strategy", "'" + name + "' is not a strategy (allowed: ankle, ankle+stepping, ankle+stepping-ss)");
    spec.strategy.stepping = *stepping;
  }
  if (root.has("stumble_recovery")) spec.strategy.stumble_recovery = root.boolean("stumble_recovery");
  if (root.has("stand_time")) spec.stand_time = root.number("stand_time", 0.0, 60.0, "s");
  if (root.has("gait")) {
    read_gait(root.table("gait", kGaitKeys), spec);
  }
  if (root.has("push")) {
    StrictTomlTable t = root.table("push", {"link", "step", "phase", "offset", "direction_deg", "impulse", "force",
                                            "duration", "point"});
    Push push;
    if (t.has("link")) push.link = t.string("link");
    push.force = read_perturbation(t, false);
    spec.push = push;
  }
  if (root.has("swing_disturbance")) {
    StrictTomlTable t = root.table("swing_disturbance", {"step", "offset", "direction_deg", "impulse", "force",
                                                         "duration", "point"});
    SwingDisturbance d;
    d.at_sole = !t.has("point");
    d.force = read_perturbation(t, true);
    spec.swing_disturbance = d;
  }
  if (root.has("termination")) read_termination(root.table("termination", kTerminationKeys), spec.termination);
  return spec;
}

EpisodeSpec load_episode_spec(const std::filesystem::path& file) {
  return parse_episode_spec(read_text_file(file), file);
}

}  // namespace dcmstress::campaign
