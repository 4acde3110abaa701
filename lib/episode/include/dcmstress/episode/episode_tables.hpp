#pragma once
/// @file
/// The [gait], [termination], [ground], [obstacle], [model] and [sensing]
/// tables, shared by episode files and campaign files (same keys, units and
/// ranges).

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

/// The tables of the world and the sensors, each with its keys.
inline constexpr std::array<std::string_view, 4> kWorldTables{"ground", "obstacle", "model", "sensing"};
inline constexpr std::array<std::string_view, 7> kGroundKeys{"friction",  "step_height",    "step_footstep",
                                                             "roughness", "roughness_cell", "stiffness",
                                                             "damping"};
inline constexpr std::array<std::string_view, 5> kObstacleKeys{"height", "footstep", "position", "depth", "width"};
inline constexpr std::array<std::string_view, 3> kModelKeys{"mass_scale", "payload_mass", "payload_point"};
inline constexpr std::array<std::string_view, 6> kSensingKeys{"joint_position_noise", "joint_velocity_noise",
                                                              "base_noise",           "base_rate_noise",
                                                              "base_velocity_noise",  "latency"};

/// The numbers of [ground], [obstacle], [model] and [sensing] (a campaign may vary each).
enum class WorldNumber {
  GroundFriction,
  GroundStepHeight,
  GroundStepFootstep,
  GroundRoughness,
  GroundRoughnessCell,
  GroundStiffness,
  GroundDamping,
  ObstacleHeight,
  ObstacleFootstep,
  ObstaclePosition,
  ObstacleDepth,
  ObstacleWidth,
  ModelMassScale,
  ModelPayloadMass,
  SensingJointPositionNoise,
  SensingJointVelocityNoise,
  SensingBaseNoise,
  SensingBaseRateNoise,
  SensingBaseVelocityNoise,
  SensingLatency,
};

/// A number of a world table: its table, key and allowed range ([lower, upper], or
/// (lower, upper] with open_lower); `integer` numbers are whole.
struct WorldNumberKey {
  WorldNumber number;
  std::string_view table, key;
  double lower, upper;
  const char* unit;
  bool integer = false;
  bool open_lower = false;
};

/// Every WorldNumber, in its order (the tables' order, each table in its keys' order but payload_point).
inline constexpr std::array<WorldNumberKey, 20> kWorldNumbers{{
    {WorldNumber::GroundFriction, "ground", "friction", 0.0, 2.0, "1"},
    {WorldNumber::GroundStepHeight, "ground", "step_height", -0.1, 0.1, "m"},
    {WorldNumber::GroundStepFootstep, "ground", "step_footstep", 2.0, 10000.0, "(footstep index)", true},
    {WorldNumber::GroundRoughness, "ground", "roughness", 0.0, 0.05, "m"},
    {WorldNumber::GroundRoughnessCell, "ground", "roughness_cell", 0.05, 1.0, "m"},
    {WorldNumber::GroundStiffness, "ground", "stiffness", 1e3, 1e8, "N/m"},
    {WorldNumber::GroundDamping, "ground", "damping", 0.4, 1e6, "N s/m"},
    {WorldNumber::ObstacleHeight, "obstacle", "height", 0.0, 0.2, "m"},
    {WorldNumber::ObstacleFootstep, "obstacle", "footstep", 2.0, 10000.0, "(footstep index)", true},
    {WorldNumber::ObstaclePosition, "obstacle", "position", 0.05, 0.95, "1"},
    {WorldNumber::ObstacleDepth, "obstacle", "depth", 0.0, 0.2, "m", false, true},
    {WorldNumber::ObstacleWidth, "obstacle", "width", 0.0, 0.5, "m", false, true},
    {WorldNumber::ModelMassScale, "model", "mass_scale", 0.5, 2.0, "1"},
    {WorldNumber::ModelPayloadMass, "model", "payload_mass", 0.0, 100.0, "kg"},
    {WorldNumber::SensingJointPositionNoise, "sensing", "joint_position_noise", 0.0, 0.1, "rad"},
    {WorldNumber::SensingJointVelocityNoise, "sensing", "joint_velocity_noise", 0.0, 10.0, "rad/s"},
    {WorldNumber::SensingBaseNoise, "sensing", "base_noise", 0.0, 0.1, "rad"},
    {WorldNumber::SensingBaseRateNoise, "sensing", "base_rate_noise", 0.0, 10.0, "rad/s"},
    {WorldNumber::SensingBaseVelocityNoise, "sensing", "base_velocity_noise", 0.0, 10.0, "m/s"},
    {WorldNumber::SensingLatency, "sensing", "latency", 0.0, 0.1, "s"},
}};

/// m, the range of each component of model.payload_point (torso link frame).
inline constexpr double kPayloadPointBound = 2.0;

/// Sets a number of a world table of `spec` (footsteps rounded to the nearest whole number).
void set_world_number(EpisodeSpec& spec, WorldNumber number, double value) noexcept;

/// Reads the world tables present in `root` ([ground], [obstacle], [model], [sensing]) into
/// `spec`. With `skip_varying`, a number of kWorldNumbers that holds an array or a table is
/// left to the caller (a campaign's list, grid or distribution).
void read_world(io::StrictTomlTable& root, EpisodeSpec& spec, bool skip_varying = false);

}  // namespace dcmstress::episode
