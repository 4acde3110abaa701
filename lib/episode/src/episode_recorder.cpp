#include "dcmstress/episode/episode_recorder.hpp"

#include <sstream>

#include "dcmstress/io/svg_line_plot.hpp"

namespace dcmstress::episode {
namespace {

void put(std::ostream& o, const Eigen::Vector3d& v) { o << ',' << v.x() << ',' << v.y() << ',' << v.z(); }

std::string xyz(const std::string& name) { return ',' + name + "_x," + name + "_y," + name + "_z"; }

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
    for (const Eigen::Vector3d* v :
         {&l.p_W_com, &l.xi_W, &l.xi_W_plan, &l.xi_W_ref, &l.v_W_ref, &l.v_W_cmd, &l.p_W_sole[0], &l.p_W_sole[1],
          &r.f_W_measured[0], &r.f_W_measured[1], &l.f_W_foot[0], &l.f_W_foot[1]})
      put(o, *v);
    o << ',' << l.dp.x() << ',' << l.dp.y() << ',' << int(l.cmp_saturated) << ',' << int(r.push) << ','
      << int(r.disturbance) << '\n';
  }
  return o.str();
}

std::string EpisodeRecorder::figure_svg(const std::string& title) const {
  io::Figure f;
  f.title = title;
  f.x_label = "time [s]";
  for (int axis = 0; axis < 2; ++axis) {
    io::Panel p;
    p.y_label = axis == 0 ? "DCM x [m]" : "DCM y [m]";
    io::Series meas{"measured", "#1f77b4", false, {}, {}}, plan{"planned", "#7f7f7f", true, {}, {}},
        ref{"reference", "#ff7f0e", false, {}, {}}, vrp{"VRP commanded", "#2ca02c", true, {}, {}};
    for (const Row& r : rows_) {
      for (io::Series* s : {&meas, &plan, &ref, &vrp}) s->x.push_back(r.t);
      meas.y.push_back(r.log.xi_W[axis]);
      plan.y.push_back(r.log.xi_W_plan[axis]);
      ref.y.push_back(r.log.xi_W_ref[axis]);
      vrp.y.push_back(r.log.v_W_cmd[axis]);
    }
    p.series = {vrp, plan, ref, meas};
    f.panels.push_back(std::move(p));
  }
  for (std::size_t i = 1; i < rows_.size(); ++i) {
    const auto &a = rows_[i - 1].log.phase, &b = rows_[i].log.phase;
    if (a.support != b.support || a.step != b.step) f.markers.push_back(rows_[i].t);
  }
  f.marker_label = "phase changes";
  if (timeline_.push) f.windows.push_back(*timeline_.push);
  if (timeline_.disturbance) f.windows.push_back(*timeline_.disturbance);
  f.window_label = "perturbation";
  return io::render_svg(f);
}

}  // namespace dcmstress::episode
