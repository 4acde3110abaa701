#include "dcmstress/episode/engine_support.hpp"

#include <string_view>

#include "dcmstress/input_error.hpp"
#include "dcmstress/sim/engine_kind.hpp"

namespace dcmstress::episode {
namespace {

/// A key of a world table holding something else than its default.
struct ChangedKey {
  const char* key;
  bool changed;
};

/// Why the reduced model cannot represent a world table's keys.
const char* lip_reason(std::string_view key) {
  if (key.starts_with("ground") || key.starts_with("obstacle")) return "its feet are points on a flat plane";
  if (key.starts_with("model")) return "its pendulum has no links";
  return "it is driven by the reference layer, not a measured state";
}

void refuse_world_keys(const EpisodeSpec& spec, const std::string& prefix, const std::string& engine) {
  const Ground g;
  const Obstacle o;
  const ModelError m;
  const Sensing n;
  const ChangedKey keys[] = {
      {"ground.friction", spec.ground.friction.has_value()},
      {"ground.step_height", spec.ground.step_height != g.step_height},
      {"ground.step_footstep", spec.ground.step_footstep != g.step_footstep},
      {"ground.roughness", spec.ground.roughness != g.roughness},
      {"ground.roughness_cell", spec.ground.roughness_cell != g.roughness_cell},
      {"ground.stiffness", spec.ground.stiffness.has_value()},
      {"ground.damping", spec.ground.damping.has_value()},
      {"obstacle.height", spec.obstacle.height != o.height},
      {"obstacle.footstep", spec.obstacle.footstep != o.footstep},
      {"obstacle.position", spec.obstacle.position != o.position},
      {"obstacle.depth", spec.obstacle.depth != o.depth},
      {"obstacle.width", spec.obstacle.width != o.width},
      {"model.mass_scale", spec.model.mass_scale != m.mass_scale},
      {"model.payload_mass", spec.model.payload_mass != m.payload_mass},
      {"model.payload_point", spec.model.payload_point != m.payload_point},
      {"sensing.joint_position_noise", spec.sensing.joint_position_noise != n.joint_position_noise},
      {"sensing.joint_velocity_noise", spec.sensing.joint_velocity_noise != n.joint_velocity_noise},
      {"sensing.base_noise", spec.sensing.base_noise != n.base_noise},
      {"sensing.base_rate_noise", spec.sensing.base_rate_noise != n.base_rate_noise},
      {"sensing.base_velocity_noise", spec.sensing.base_velocity_noise != n.base_velocity_noise},
      {"sensing.latency", spec.sensing.latency != n.latency},
  };
  for (const ChangedKey& k : keys) {
    if (!k.changed) continue;
    throw InputError(prefix + k.key + ": the " + engine + " engine cannot represent it: " + lip_reason(k.key) +
                     " (allowed: the default, or a whole-body engine: bullet, mujoco)");
  }
}

}  // namespace

void check_engine_support(const EpisodeSpec& spec, const std::string& where) {
  if (sim::simulates_whole_body(spec.engine)) return;
  const std::string prefix = where.empty() ? std::string() : where + ": ";
  const std::string engine(sim::engine_name(spec.engine));
  if (spec.push && !spec.push->force.point.isZero()) {
    throw InputError(prefix + "push.point: the " + engine +
                     " engine pushes the centre of mass and cannot represent a point of "
                     "application on the link (allowed: no point, or [0, 0, 0])");
  }
  if (spec.swing_disturbance && !spec.swing_disturbance->at_sole) {
    throw InputError(prefix + "swing_disturbance.point: the " + engine +
                     " engine moves the swing sole by the force and cannot represent "
                     "a point of application on the foot (allowed: no point, the sole centre)");
  }
  if (spec.controller)
    throw InputError(prefix + "controller: the " + engine +
                     " engine has no whole-body controller: it is driven by the reference layer (allowed: no "
                     "controller, or a whole-body engine: bullet, mujoco)");
  refuse_world_keys(spec, prefix, engine);
}

}  // namespace dcmstress::episode
