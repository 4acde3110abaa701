// The episode recorder on synthetic ticks (no simulation): the time series
// has its header and one row per tick holding the tick's values; the figure
// is an SVG; the timeline given at the start is kept.

#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "dcmstress/episode/episode_recorder.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using namespace dcmstress::episode;
using dcmstress::dcm::Support;

namespace {

/// Ticks at 1 ms; the phase changes from the initial DS to step 1's SS at tick 2.
void feed(EpisodeRecorder& recorder, int ticks) {
  dcmstress::control::TickLog log;
  dcmstress::sim::RobotState state;
  state.feet.resize(2);
  for (int k = 0; k < ticks; ++k) {
    const double t = 1.5 + 0.001 * k;
    log.t = t - 1.5;
    log.phase =
        k < 2 ? dcmstress::dcm::Phase{0, Support::Double, log.t} : dcmstress::dcm::Phase{1, Support::Single, 0.0};
    log.p_W_com = Eigen::Vector3d(0.01 * k, 0.0, 0.925);
    log.xi_W = Eigen::Vector3d(0.02 * k, -0.5, 0.925);
    log.xi_W_plan = Eigen::Vector3d(0.02 * k, -0.25, 0.925);
    log.v_W_cmd = Eigen::Vector3d(0.125, 0.0, 0.0);
    log.dp = Eigen::Vector2d(0.0, 0.0625 * k);
    log.cmp_saturated = k == 1;
    state.feet[0].f_W = Eigen::Vector3d(0.0, 0.0, 375.0);
    state.feet[1].f_W = Eigen::Vector3d(0.0, 0.0, 374.5);
    recorder.on_tick(TickRecord{t, &log, &state, k == 2, false});
  }
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

TEST_CASE("the time series has its header and one row per tick", "[episode_recorder]") {
  EpisodeRecorder recorder;
  CHECK(lines_of(recorder.csv()).size() == 1);
  feed(recorder, 3);
  const std::vector<std::string> lines = lines_of(recorder.csv());
  REQUIRE(lines.size() == 1 + 3);
  const std::string& header = lines[0];
  CHECK_THAT(header, StartsWith("t,walk_t,phase,step,com_x,com_y,com_z,xi_x,xi_y,xi_z,xi_plan_x,"));
  CHECK_THAT(header, Contains(",f_lfoot_z,f_rfoot_x,") && Contains(",f_cmd_rfoot_z,dp_x,dp_y,"));
  CHECK(header.ends_with(",dp_x,dp_y,cmp_saturated,push,disturbance"));
  const auto columns = [](const std::string& line) { return std::count(line.begin(), line.end(), ',') + 1; };
  CHECK(columns(header) == 4 + 12 * 3 + 5);
  for (const std::string& line : lines) CHECK(columns(line) == columns(header));
  CHECK_THAT(lines[1], StartsWith("1.5,0,DS,0,0,0,0.925,0,-0.5,0.925,0,-0.25,0.925,"));
  CHECK(lines[1].ends_with(",0,0,0,0,0"));
  CHECK_THAT(lines[2], StartsWith("1.501,0.001,DS,0,0.01,0,0.925,0.02,-0.5,"));
  CHECK(lines[2].ends_with(",0,0.0625,1,0,0"));
  CHECK_THAT(lines[3], StartsWith("1.502,0.002,SS,1,"));
  CHECK_THAT(lines[3], Contains(",0,0,375,0,0,374.5,"));  // measured foot forces
  CHECK(lines[3].ends_with(",0,0.125,0,1,0"));
}

TEST_CASE("the figure is an SVG with the perturbation window of the timeline", "[episode_recorder]") {
  EpisodeRecorder recorder;
  EpisodeTimeline timeline;
  timeline.walk_start = 1.5;
  timeline.walk_end = 8.2;
  timeline.push = std::make_pair(1.5005, 1.5015);
  recorder.on_start(timeline);
  CHECK(recorder.timeline().walk_end == 8.2);
  REQUIRE(recorder.timeline().push);
  CHECK(recorder.timeline().push->second == 1.5015);
  feed(recorder, 3);
  const std::string svg = recorder.figure_svg("DCM, a <test> & more");
  CHECK_THAT(svg, StartsWith("<svg"));
  CHECK_THAT(svg, Contains("</svg>"));
  CHECK_THAT(svg, Contains("DCM x [m]") && Contains("DCM y [m]") && Contains("measured"));
  CHECK_THAT(svg, Contains("perturbation") && Contains("phase changes"));
  CHECK_THAT(svg, Contains("a &lt;test&gt; &amp; more"));

  EpisodeRecorder unpushed;  // no window, no phase change: neither legend
  feed(unpushed, 2);
  const std::string plain = unpushed.figure_svg("DCM");
  CHECK_THAT(plain, StartsWith("<svg"));
  CHECK_THAT(plain, !Contains("perturbation") && !Contains("phase changes"));
}
