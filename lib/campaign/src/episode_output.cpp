#include "dcmstress/campaign/episode_output.hpp"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "dcmstress/campaign/svg_plot.hpp"

namespace dcmstress::campaign {
namespace {

void put(std::ostream& o, const Eigen::Vector3d& v) { o << ',' << v.x() << ',' << v.y() << ',' << v.z(); }

std::string xyz(const std::string& name) { return ',' + name + "_x," + name + "_y," + name + "_z"; }

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

void EpisodeRecorder::on_tick(const TickRecord& r) {
  rows_.push_back({r.t, *r.control, {r.state->feet[0].f_W, r.state->feet[1].f_W}, r.push_active, r.disturbance_active});
}

std::string EpisodeRecorder::csv() const {
  std::ostringstream o;
  o.precision(9);
  o << "t,walk_t,phase,step" << xyz("com") << xyz("xi") << xyz("xi_plan") << xyz("xi_ref") << xyz("v_ref")
    << xyz("v_cmd") << xyz("lfoot") << xyz("rfoot") << xyz("f_lfoot") << xyz("f_rfoot") << xyz("f_cmd_lfoot")
    << xyz("f_cmd_rfoot") << ",dp_x,dp_y,cmp_saturated,push,disturbance\n";
  for (const Row& r : rows_) {
    const control::TickLog& l = r.log;
    o << r.t << ',' << l.t << ',' << (l.phase.support == dcm::Support::Single ? "SS" : "DS") << ',' << l.phase.step;
    for (const Eigen::Vector3d* v : {&l.p_W_com, &l.xi_W, &l.xi_W_plan, &l.xi_W_ref, &l.v_W_ref, &l.v_W_cmd,
                                     &l.p_W_sole[0], &l.p_W_sole[1], &r.f_W_measured[0], &r.f_W_measured[1],
                                     &l.f_W_foot[0], &l.f_W_foot[1]})
      put(o, *v);
    o << ',' << l.dp.x() << ',' << l.dp.y() << ',' << int(l.cmp_saturated) << ',' << int(r.push) << ','
      << int(r.disturbance) << '\n';
  }
  return o.str();
}

std::string EpisodeRecorder::figure_svg(const std::string& title) const {
  Figure f;
  f.title = title;
  f.x_label = "time [s]";
  for (int axis = 0; axis < 2; ++axis) {
    Panel p;
    p.y_label = axis == 0 ? "DCM x [m]" : "DCM y [m]";
    Series meas{"measured", "#1f77b4", false, {}, {}}, plan{"planned", "#7f7f7f", true, {}, {}},
        ref{"reference", "#ff7f0e", false, {}, {}}, vrp{"VRP commanded", "#2ca02c", true, {}, {}};
    for (const Row& r : rows_) {
      for (Series* s : {&meas, &plan, &ref, &vrp}) s->x.push_back(r.t);
      meas.y.push_back(r.log.xi_W[axis]);
      plan.y.push_back(r.log.xi_W_plan[axis]);
      ref.y.push_back(r.log.xi_W_ref[axis]);
      vrp.y.push_back(r.log.v_W_cmd[axis]);
    }
    p.series = {vrp, plan, ref, meas};
    f.panels.push_back(std::move(p));
  }
  for (std::size_t i = 1; i < rows_.size(); ++i) {
    const auto& a = rows_[i - 1].log.phase, &b = rows_[i].log.phase;
    if (a.support != b.support || a.step != b.step) f.markers.push_back(rows_[i].t);
  }
  f.marker_label = "phase changes";
  if (timeline_.push) f.windows.push_back(*timeline_.push);
  if (timeline_.disturbance) f.windows.push_back(*timeline_.disturbance);
  f.window_label = "perturbation";
  return render_svg(f);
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
  j["touchdown_errors"] = nlohmann::json::array();
  j["touchdowns"] = nlohmann::json::array();
  for (const TouchdownRecord& td : r.touchdowns) {
    j["touchdown_errors"].push_back(td.error());
    j["touchdowns"].push_back(
        {{"footstep", td.footstep}, {"t", td.t}, {"target", vec(td.p_W_target)}, {"landed", vec(td.p_W_landed)},
         {"yaw_target", td.yaw_target}, {"yaw_landed", td.yaw_landed}});
  }
  j["strategy"] = control::strategy_name(spec.strategy);
  j["gait"] = {{"steps", spec.gait.steps},       {"step_length", spec.gait.step_length},
               {"step_lateral", spec.gait.step_lateral}, {"step_width", spec.step_width ? nlohmann::json(*spec.step_width) : nlohmann::json("robot stance")},
               {"turn_rad", spec.gait.turn},      {"t_ss", spec.t_ss},
               {"t_ds", spec.t_ds}};
  return j;
}

void write_file_atomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path tmp = file.string() + ".part";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error(tmp.string() + ": write failed");
  }
  std::filesystem::rename(tmp, file);
}

void write_episode_outputs(const std::filesystem::path& out, const EpisodeSpec& spec, const EpisodeResult& result,
                           const EpisodeRecorder& recorder) {
  std::filesystem::create_directories(out);
  write_file_atomically(out / "timeseries.csv", recorder.csv());
  write_file_atomically(out / "summary.json", summary_json(spec, result).dump(2) + "\n");
  write_file_atomically(out / "dcm.svg",
                        recorder.figure_svg("DCM, " + control::strategy_name(spec.strategy) + ": " +
                                            std::string(to_string(result.outcome)) + " (" + result.reason + ")"));
}

}  // namespace dcmstress::campaign
