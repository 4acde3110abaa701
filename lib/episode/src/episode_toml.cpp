#include "dcmstress/episode/episode_toml.hpp"

#include <cstdint>

#include "dcmstress/episode/episode_tables.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/io/strict_toml_table.hpp"
#include "dcmstress/io/text_file.hpp"

namespace dcmstress::episode {

using io::StrictTomlTable;

namespace {

/// The largest seed: 2^53 - 1, the largest whole number a TOML float holds exactly.
constexpr double kMaxSeed = 9007199254740991.0;

/// Timing, direction, magnitude and duration of a perturbation.
Perturbation read_perturbation(StrictTomlTable& t, bool single_support_only) {
  Perturbation p;
  p.at.step = static_cast<std::size_t>(t.whole_number("step", 0, 10000, "(step index)"));
  p.at.support = single_support_only
                     ? dcm::Support::Single
                     : (t.has("phase") ? parse_support(t.string("phase"), t.where("phase")) : dcm::Support::Single);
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

sim::EngineKind parse_engine(const std::string& name, const std::string& where) {
  const auto engine = sim::engine_from_name(name);
  if (!engine)
    throw InputError(where + ": '" + name + "' is not an engine (allowed: " + std::string(sim::engine_names()) + ")");
  return *engine;
}

control::WholeBodyKind parse_controller(const std::string& name, const std::string& where) {
  const auto kind = control::whole_body_kind_from_name(name);
  if (!kind)
    throw InputError(where + ": '" + name + "' is not a whole-body controller (allowed: inverse-dynamics, qp)");
  return *kind;
}

EpisodeSpec parse_episode_spec(const std::string& toml_text, const std::filesystem::path& file) {
  const toml::table document = io::parse_toml(toml_text, file);
  StrictTomlTable root(document, file, "",
                       {"robot", "engine", "controller", "strategy", "stumble_recovery", "stand_time", "gait", "push",
                        "swing_disturbance", "termination", "ground", "obstacle", "model", "sensing", "seed"});
  EpisodeSpec spec;
  if (root.has("robot")) spec.robot = root.string("robot");
  if (root.has("engine")) spec.engine = parse_engine(root.string("engine"), root.where("engine"));
  if (root.has("controller")) spec.controller = parse_controller(root.string("controller"), root.where("controller"));
  if (root.has("strategy")) {
    const std::string name = root.string("strategy");
    const auto stepping = control::stepping_from_name(name);
    if (!stepping)
      root.error("strategy", "'" + name + "' is not a strategy (allowed: ankle, ankle+stepping, ankle+stepping-ss)");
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
    StrictTomlTable t =
        root.table("swing_disturbance", {"step", "offset", "direction_deg", "impulse", "force", "duration", "point"});
    SwingDisturbance d;
    d.at_sole = !t.has("point");
    d.force = read_perturbation(t, true);
    spec.swing_disturbance = d;
  }
  if (root.has("termination")) read_termination(root.table("termination", kTerminationKeys), spec.termination);
  read_world(root, spec);
  if (root.has("seed")) spec.seed = static_cast<std::uint64_t>(root.whole_number("seed", 0.0, kMaxSeed, "(integer)"));
  return spec;
}

EpisodeSpec load_episode_spec(const std::filesystem::path& file) {
  return parse_episode_spec(io::read_text_file(file), file);
}

std::string located_in_file(const std::filesystem::path& file, const std::string& message) {
  const toml::table document = io::parse_toml(io::read_text_file(file), file);
  const std::string key = message.substr(0, message.find_first_of(": "));
  const toml::node* node = key.empty() ? nullptr : document.at_path(key).node();
  if (!node) return file.string() + ": " + message;
  return file.string() + ":" + std::to_string(node->source().begin.line) + ": " + message;
}

}  // namespace dcmstress::episode
