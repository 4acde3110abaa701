// What `dcmstress episode` writes, from a hand-made result and synthetic
// ticks (no simulation): summary.json holds the outcome, reason, metrics,
// touchdowns and the strategy; write_episode_outputs creates the folder and
// writes timeseries.csv, summary.json and dcm.svg.

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "dcmstress/episode/episode_output.hpp"
#include "dcmstress/test/cli_runner.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using namespace dcmstress::episode;
using dcmstress::test::read_file;
using dcmstress::test::scratch_dir;
namespace fs = std::filesystem;

namespace {

EpisodeResult fallen() {
  EpisodeResult r;
  r.outcome = Outcome::Fell;
  r.reason = "pelvis_low";
  r.fall_time = 3.25;
  r.end_time = 3.5;
  r.steps_completed = 2;
  r.max_dcm_error = 0.25;
  r.rms_dcm_error = 0.125;
  r.max_step_adjustment = 0.0625;
  TouchdownRecord t;
  t.footstep = 2;
  t.t = 2.1;
  t.p_W_target = Eigen::Vector3d(0.15, 0.113, 0.0);
  t.p_W_landed = Eigen::Vector3d(0.18, 0.153, 0.0);  // 0.05 m off
  t.yaw_target = 0.0;
  t.yaw_landed = 0.01;
  r.touchdowns = {t};
  r.swing_touchdown_error_x = -0.03;
  return r;
}

EpisodeSpec ankle() {
  EpisodeSpec spec;
  spec.strategy.stepping = dcmstress::control::Stepping::Off;
  spec.gait.steps = 4;
  return spec;
}

}  // namespace

TEST_CASE("summary.json holds the outcome, the metrics and the touchdowns", "[episode_output]") {
  const nlohmann::json j = summary_json(ankle(), fallen());
  CHECK(j["outcome"] == "fell");
  CHECK(j["reason"] == "pelvis_low");
  CHECK(j["fall_time"] == 3.25);
  CHECK(j["end_time"] == 3.5);
  CHECK(j["steps_completed"] == 2);
  CHECK(j["max_dcm_error"] == 0.25);
  CHECK(j["rms_dcm_error"] == 0.125);
  CHECK(j["max_step_adjustment"] == 0.0625);
  CHECK(j["swing_touchdown_error_x"] == -0.03);
  REQUIRE(j["touchdown_errors"].size() == 1);
  CHECK(j["touchdown_errors"][0].get<double>() == Approx(0.05));
  REQUIRE(j["touchdowns"].size() == 1);
  CHECK(j["touchdowns"][0]["footstep"] == 2);
  CHECK(j["touchdowns"][0]["t"] == 2.1);
  CHECK(j["touchdowns"][0]["target"] == nlohmann::json({0.15, 0.113, 0.0}));
  CHECK(j["touchdowns"][0]["landed"] == nlohmann::json({0.18, 0.153, 0.0}));
  CHECK(j["touchdowns"][0]["yaw_landed"] == 0.01);
  CHECK(j["strategy"] == "ankle");
  CHECK(j["gait"]["steps"] == 4);
  CHECK(j["gait"]["step_width"] == "robot stance");
  CHECK(j["gait"]["t_ss"] == 0.5);

  EpisodeResult recovered;
  recovered.outcome = Outcome::Recovered;
  recovered.reason = "walk_completed";
  EpisodeSpec wide = ankle();
  wide.step_width = 0.3;
  wide.strategy = {};
  const nlohmann::json k = summary_json(wide, recovered);
  CHECK(k["outcome"] == "recovered");
  CHECK(k["fall_time"].is_null());
  CHECK_FALSE(k.contains("swing_touchdown_error_x"));
  CHECK(k["touchdowns"].empty());
  CHECK(k["touchdowns"].is_array());
  CHECK(k["gait"]["step_width"] == 0.3);
  CHECK(k["strategy"] == "ankle+stepping");
}

TEST_CASE("write_episode_outputs creates the folder and writes its three files", "[episode_output]") {
  EpisodeRecorder recorder;
  dcmstress::control::TickLog log;
  dcmstress::sim::RobotState state;
  state.feet.resize(2);
  for (int k = 0; k < 4; ++k) {
    log.t = 0.001 * k;
    recorder.on_tick(TickRecord{1.5 + log.t, &log, &state, false, false});
  }
  const fs::path out = scratch_dir() / "episode-out" / "nested";
  fs::remove_all(scratch_dir() / "episode-out");
  write_episode_outputs(out, ankle(), fallen(), recorder);
  const std::string csv = read_file(out / "timeseries.csv");
  CHECK(csv == recorder.csv());
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 4);
  const nlohmann::json summary = nlohmann::json::parse(read_file(out / "summary.json"));
  CHECK(summary == summary_json(ankle(), fallen()));
  const std::string svg = read_file(out / "dcm.svg");
  CHECK_THAT(svg, StartsWith("<svg"));
  CHECK_THAT(svg, Contains("DCM, ankle: fell (pelvis_low)"));
  std::size_t files = 0;
  for ([[maybe_unused]] const fs::directory_entry& entry : fs::directory_iterator(out)) ++files;
  CHECK(files == 3);  // no .part file left behind
}
