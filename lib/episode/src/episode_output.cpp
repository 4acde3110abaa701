#include "dcmstress/episode/episode_output.hpp"

#include <system_error>

#include <nlohmann/json.hpp>

#include "dcmstress/control/strategy.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/io/text_file.hpp"

namespace dcmstress::episode {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

nlohmann::json world_json(const EpisodeSpec& spec) {
  const auto optional = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); };
  const Ground& g = spec.ground;
  const Obstacle& o = spec.obstacle;
  const Sensing& n = spec.sensing;
  return {{"seed", spec.seed},
          {"ground",
           {{"friction", optional(g.friction)},
            {"step_height", g.step_height},
            {"step_footstep", g.step_footstep},
            {"roughness", g.roughness},
            {"roughness_cell", g.roughness_cell},
            {"stiffness", optional(g.stiffness)},
            {"damping", optional(g.damping)}}},
          {"obstacle",
           {{"height", o.height},
            {"footstep", o.footstep},
            {"position", o.position},
            {"depth", o.depth},
            {"width", o.width}}},
          {"model",
           {{"mass_scale", spec.model.mass_scale},
            {"payload_mass", spec.model.payload_mass},
            {"payload_point", vec(spec.model.payload_point)}}},
          {"sensing",
           {{"joint_position_noise", n.joint_position_noise},
            {"joint_velocity_noise", n.joint_velocity_noise},
            {"base_noise", n.base_noise},
            {"base_rate_noise", n.base_rate_noise},
            {"base_velocity_noise", n.base_velocity_noise},
            {"latency", n.latency}}}};
}

nlohmann::json summary_json(const EpisodeSpec& spec, const EpisodeResult& r) {
  nlohmann::json j;
  j["outcome"] = std::string(to_string(r.outcome));
  j["reason"] = r.reason;
  j["fall_time"] = r.fall_time ? nlohmann::json(*r.fall_time) : nlohmann::json(nullptr);
  j["end_time"] = r.end_time;
  j["steps_completed"] = r.steps_completed;
  j["max_dcm_error"] = r.max_dcm_error;
  j["rms_dcm_error"] = r.rms_dcm_error;
  j["max_step_adjustment"] = r.max_step_adjustment;
  if (r.swing_touchdown_error_x) j["swing_touchdown_error_x"] = *r.swing_touchdown_error_x;
  const auto optional = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); };
  const Indicators& in = r.indicators;
  j["indicators"] = {
      {"time_to_recover", optional(in.time_to_recover)}, {"recovery_steps", in.recovery_steps},
      {"max_step_adjustment", r.max_step_adjustment},    {"peak_torque_fraction", optional(in.peak_torque_fraction)},
      {"joint_work", optional(in.joint_work)},           {"max_torso_tilt", optional(in.max_torso_tilt)},
      {"min_cop_margin", optional(in.min_cop_margin)}};
  if (!spec.world_is_default()) {
    j["indicators"]["max_foot_slip"] = optional(in.max_foot_slip);
    j["indicators"]["touchdown_advance"] = optional(in.touchdown_advance);
    j["world"] = world_json(spec);
  }
  j["touchdown_errors"] = nlohmann::json::array();
  j["touchdowns"] = nlohmann::json::array();
  for (const TouchdownRecord& td : r.touchdowns) {
    j["touchdown_errors"].push_back(td.error());
    j["touchdowns"].push_back({{"footstep", td.footstep},
                               {"t", td.t},
                               {"target", vec(td.p_W_target)},
                               {"landed", vec(td.p_W_landed)},
                               {"yaw_target", td.yaw_target},
                               {"yaw_landed", td.yaw_landed}});
  }
  j["engine"] = sim::engine_name(spec.engine);
  j["controller"] = control::to_string(r.controller);
  j["strategy"] = control::strategy_name(spec.strategy);
  j["gait"] = gait_json(spec);
  return j;
}

nlohmann::json gait_json(const EpisodeSpec& spec) {
  return {{"steps", spec.gait.steps},
          {"step_length", spec.gait.step_length},
          {"step_lateral", spec.gait.step_lateral},
          {"step_width", spec.step_width ? nlohmann::json(*spec.step_width) : nlohmann::json("robot stance")},
          {"turn_rad", spec.gait.turn},
          {"t_ss", spec.t_ss},
          {"t_ds", spec.t_ds},
          {"swing_apex", spec.swing_apex}};
}

io::OutputLock lock_episode_folder(const std::filesystem::path& out) {
  std::error_code ec;
  if (std::filesystem::exists(out, ec) && !std::filesystem::is_directory(out, ec))
    throw InputError("--out " + out.string() + ": exists and is not a folder");
  io::OutputLock lock(out);
  if (std::filesystem::exists(out / "campaign.json", ec))
    throw InputError("--out " + out.string() +
                     ": holds the results of a campaign (run, merge or max-push), whose summary.json an episode "
                     "would overwrite; use another folder");
  return lock;
}

void write_episode_outputs(const std::filesystem::path& out, const EpisodeSpec& spec, const EpisodeResult& result,
                           const EpisodeRecorder& recorder) {
  std::filesystem::create_directories(out);
  io::write_file_atomically(out / "timeseries.csv", recorder.csv());
  io::write_file_atomically(out / "summary.json", summary_json(spec, result).dump(2) + "\n");
  io::write_file_atomically(out / "dcm.svg",
                            recorder.figure_svg("DCM, " + control::strategy_name(spec.strategy) + ": " +
                                                std::string(to_string(result.outcome)) + " (" + result.reason + ")"));
}

}  // namespace dcmstress::episode
