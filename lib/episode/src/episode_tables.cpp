#include "dcmstress/episode/episode_tables.hpp"

#include <cmath>
#include <numbers>
#include <span>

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

void set_world_number(EpisodeSpec& spec, WorldNumber number, double value) noexcept {
  const auto index = static_cast<std::size_t>(std::llround(value));
  switch (number) {
    case WorldNumber::GroundFriction: spec.ground.friction = value; break;
    case WorldNumber::GroundStepHeight: spec.ground.step_height = value; break;
    case WorldNumber::GroundStepFootstep: spec.ground.step_footstep = index; break;
    case WorldNumber::GroundRoughness: spec.ground.roughness = value; break;
    case WorldNumber::GroundRoughnessCell: spec.ground.roughness_cell = value; break;
    case WorldNumber::GroundStiffness: spec.ground.stiffness = value; break;
    case WorldNumber::GroundDamping: spec.ground.damping = value; break;
    case WorldNumber::ObstacleHeight: spec.obstacle.height = value; break;
    case WorldNumber::ObstacleFootstep: spec.obstacle.footstep = index; break;
    case WorldNumber::ObstaclePosition: spec.obstacle.position = value; break;
    case WorldNumber::ObstacleDepth: spec.obstacle.depth = value; break;
    case WorldNumber::ObstacleWidth: spec.obstacle.width = value; break;
    case WorldNumber::ModelMassScale: spec.model.mass_scale = value; break;
    case WorldNumber::ModelPayloadMass: spec.model.payload_mass = value; break;
    case WorldNumber::SensingJointPositionNoise: spec.sensing.joint_position_noise = value; break;
    case WorldNumber::SensingJointVelocityNoise: spec.sensing.joint_velocity_noise = value; break;
    case WorldNumber::SensingBaseNoise: spec.sensing.base_noise = value; break;
    case WorldNumber::SensingBaseRateNoise: spec.sensing.base_rate_noise = value; break;
    case WorldNumber::SensingBaseVelocityNoise: spec.sensing.base_velocity_noise = value; break;
    case WorldNumber::SensingLatency: spec.sensing.latency = value; break;
  }
}

namespace {

std::span<const std::string_view> keys_of(std::string_view table) {
  if (table == "ground") return kGroundKeys;
  if (table == "obstacle") return kObstacleKeys;
  if (table == "model") return kModelKeys;
  return kSensingKeys;
}

}  // namespace

void read_world(io::StrictTomlTable& root, EpisodeSpec& spec, bool skip_varying) {
  for (const std::string_view name : kWorldTables) {
    if (!root.has(name)) continue;
    io::StrictTomlTable t = root.table(name, keys_of(name));
    for (const WorldNumberKey& n : kWorldNumbers) {
      if (n.table != name || !t.has(n.key)) continue;
      const toml::node_type type = t.type(n.key);
      if (skip_varying && (type == toml::node_type::array || type == toml::node_type::table)) continue;
      set_world_number(spec, n.number,
                       n.integer ? t.whole_number(n.key, n.lower, n.upper, n.unit)
                                 : t.number(n.key, n.lower, n.upper, n.unit, n.open_lower));
    }
    if (name == "model" && t.has("payload_point"))
      spec.model.payload_point = t.vector<3>("payload_point", -kPayloadPointBound, kPayloadPointBound, "m");
  }
}

}  // namespace dcmstress::episode
