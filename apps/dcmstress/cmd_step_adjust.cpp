/// @file
/// `dcmstress step-adjust`: one push recovery solve (seed paper section IV)
/// at a time of a footstep file's walk, as JSON.

#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "dcmstress/dcm/phase.hpp"
#include "dcmstress/dcm/step_adjuster.hpp"
#include "dcmstress/episode/footstep_csv.hpp"
#include "dcmstress/input_error.hpp"
#include "gait_options.hpp"

namespace dcmstress::app {

namespace {

struct StepAdjustOptions {
  GaitOptions gait;
  double time = 0.0;                       ///< s, global time of the walk
  std::string xi_err;                      ///< "X,Y", m
  std::string virtual_foot = "0.10,0.06";  ///< "L,W", m, full length and width
  std::string step_box = "0.20,0.15";      ///< "DX,DY", m, half sizes around the nominal step
  double min_foot_distance = 0.18;         ///< m
};

nlohmann::ordered_json to_json(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }
nlohmann::ordered_json to_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::ordered_json to_json(const dcm::StepAdjustment& a) {
  nlohmann::ordered_json set = nlohmann::ordered_json::array();
  for (std::size_t j = 0; j < a.ankle_set.size(); ++j) {
    set.push_back(to_json(a.ankle_set.vertex(j)));
  }
  nlohmann::ordered_json out{
      {"phase", a.phase.support == dcm::Support::Single ? "SS" : "DS"},
      {"step", a.phase.step},
      {"t_local", a.phase.t},
      {"xi_err", to_json(a.xi_err)},
      {"ankle_set", set},
      {"xi_ankle", to_json(a.xi_ankle)},
      {"xi_step", to_json(a.xi_step)},
  };
  if (a.adjusted_footstep) {
    out["adjusted_footstep"] = *a.adjusted_footstep;
    out["f_step"] = a.f_step;
    out["dp"] = to_json(a.dp);
    out["p_nominal"] = to_json(a.p_W_nominal);
    out["p_adjusted"] = to_json(a.p_W_adjusted);
    out["clamped"] = a.clamped;
  } else {
    for (const char* key : {"adjusted_footstep", "f_step", "dp", "p_nominal", "p_adjusted", "clamped"}) {
      out[key] = nullptr;
    }
  }
  return out;
}

void run_step_adjust(const StepAdjustOptions& options) {
  const dcm::Timing timing = checked_timing(options.gait);
  const Eigen::Vector2d xi_err = parse_pair("--xi-err", options.xi_err);
  const Eigen::Vector2d foot = parse_pair("--virtual-foot", options.virtual_foot);
  require_positive("--virtual-foot length", foot.x(), "m");
  require_positive("--virtual-foot width", foot.y(), "m");
  const Eigen::Vector2d box = parse_pair("--step-box", options.step_box);
  require_positive("--step-box DX", box.x(), "m");
  require_positive("--step-box DY", box.y(), "m");
  require_positive("--min-foot-distance", options.min_foot_distance, "m");
  const dcm::FootstepPlan plan = episode::read_footstep_csv(options.gait.footsteps);
  const double duration = dcm::walk_duration(timing, plan.size());
  if (!(options.time >= 0.0 && options.time <= duration)) {
    std::ostringstream msg;
    msg << "--time: " << options.time << " s is outside the walk; allowed 0 to " << duration << " s";
    throw InputError(msg.str());
  }

  const dcm::StepAdjuster adjuster(timing, dcm::ConvexPolygon::rectangle(foot.x() / 2, foot.y() / 2),
                                   dcm::StepLimits{box.x(), box.y(), options.min_foot_distance});
  const dcm::Phase phase = dcm::find_phase(timing, plan.size(), options.time);
  nlohmann::ordered_json out = to_json(adjuster.solve(plan, phase, xi_err));
  out["time"] = options.time;
  std::cout << out.dump(2) << "\n";
}

}  // namespace

void add_step_adjust_command(CLI::App& app) {
  auto options = std::make_shared<StepAdjustOptions>();
  CLI::App* cmd =
      add_command(app, "step-adjust",
                  "Solve one push recovery (the paper's stepping strategy) on a footstep plan, as JSON",
                  "One push recovery solve on a footstep file's plan: the ankle set, the split of the DCM error "
                  "into xi_ankle and xi_step, f_step, dp and the adjusted footstep after clamping, as JSON. "
                  "Vectors are world-frame xy (m); footstep k is line k+2 of the file (after the header).");
  add_gait_options(*cmd, options->gait);
  cmd->add_option("--time", options->time, "global time of the walk, s (0 = start of the initial double support)")
      ->required();
  cmd->add_option("--xi-err", options->xi_err, "DCM error X,Y = measured - planned, m (world frame)")->required();
  cmd->add_option("--virtual-foot", options->virtual_foot, "virtual foot L,W (full length and width), m")
      ->capture_default_str();
  cmd->add_option("--step-box", options->step_box, "half sizes DX,DY of the box around the nominal step, m")
      ->capture_default_str();
  cmd->add_option("--min-foot-distance", options->min_foot_distance, "minimum lateral foot distance, m")
      ->capture_default_str();
  cmd->callback([options] { run_step_adjust(*options); });
}

}  // namespace dcmstress::app
