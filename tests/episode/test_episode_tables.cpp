// The [gait] and [termination] tables that episode and campaign files share:
// present keys are read (turn_deg in radians, step_width into the spec),
// absent ones keep their values, the allowed key sets, and the ranges, each
// error naming file, line and key.

#include <catch2/catch.hpp>

#include <algorithm>
#include <numbers>
#include <string>

#include <toml++/toml.h>

#include "../input_error_message.hpp"
#include "dcmstress/episode/episode_tables.hpp"
#include "dcmstress/io/strict_toml_table.hpp"

using Catch::Matchers::Contains;
using namespace dcmstress::episode;
using dcmstress::io::StrictTomlTable;
using dcmstress::test::input_error_message;

namespace {

EpisodeSpec gait(const std::string& body, EpisodeSpec spec = {}) {
  const toml::table document = dcmstress::io::parse_toml("[gait]\n" + body, "g.toml");
  StrictTomlTable root(document, "g.toml", "", {"gait"});
  read_gait(root.table("gait", kGaitKeys), spec);
  return spec;
}

Termination termination(const std::string& body) {
  const toml::table document = dcmstress::io::parse_toml("[termination]\n" + body, "t.toml");
  StrictTomlTable root(document, "t.toml", "", {"termination"});
  Termination t;
  read_termination(root.table("termination", kTerminationKeys), t);
  return t;
}

}  // namespace

TEST_CASE("the key sets of [gait] and [termination]", "[episode_tables]") {
  for (const char* key :
       {"steps", "step_length", "step_lateral", "step_width", "turn_deg", "t_ss", "t_ds", "swing_apex"})
    CHECK(std::find(kGaitKeys.begin(), kGaitKeys.end(), key) != kGaitKeys.end());
  CHECK(kGaitKeys.size() == 8);
  for (const char* key : {"settle_time", "walk_to_end", "dcm_error_bound", "hold_time", "max_time"})
    CHECK(std::find(kTerminationKeys.begin(), kTerminationKeys.end(), key) != kTerminationKeys.end());
  CHECK(kTerminationKeys.size() == 5);
}

TEST_CASE("[gait] reads the keys present and leaves the others", "[episode_tables]") {
  EpisodeSpec before;
  before.t_ss = 0.9;
  before.step_width = 0.25;
  const EpisodeSpec s = gait("steps = 4\nturn_deg = -30\nt_ds = 0.02\n", before);
  CHECK(s.gait.steps == 4);
  CHECK(s.gait.turn == Approx(-30 * std::numbers::pi / 180));
  CHECK(s.t_ds == 0.02);
  CHECK(s.t_ss == 0.9);
  CHECK(s.step_width == 0.25);
  CHECK(s.gait.step_length == EpisodeSpec{}.gait.step_length);
  const EpisodeSpec w = gait("step_width = 0.3\nstep_length = 0.5\nstep_lateral = -0.3\nswing_apex = 0\n");
  CHECK(w.step_width == 0.3);
  CHECK(w.gait.step_width == EpisodeSpec{}.gait.step_width);  // the spec's step_width replaces it later
  CHECK(w.gait.step_length == 0.5);
  CHECK(w.gait.step_lateral == -0.3);
  CHECK(w.swing_apex == 0.0);
}

TEST_CASE("[gait] values out of range name file, line and key", "[episode_tables]") {
  const auto error_of = [](const std::string& body) { return input_error_message([&] { gait(body); }); };
  CHECK_THAT(error_of("steps = 0\n"), Contains("g.toml:2: gait.steps: 0 is out of range"));
  CHECK_THAT(error_of("t_ss = 0.05\n"), Contains("g.toml:2: gait.t_ss: 0.05 is out of range"));
  CHECK_THAT(error_of("t_ds = 0.01\n"), Contains("gait.t_ds: 0.01 is out of range"));
  CHECK_THAT(error_of("step_width = 0\n"), Contains("gait.step_width: 0 is out of range"));
  CHECK_THAT(error_of("turn_deg = 46\n"), Contains("gait.turn_deg: 46 is out of range"));
  CHECK_THAT(error_of("step_length = 0.6\n"), Contains("gait.step_length: 0.6 is out of range"));
  CHECK_THAT(error_of("swing_apex = \"high\"\n"), Contains("g.toml:2: gait.swing_apex: expected a number"));
  CHECK_THAT(error_of("stpes = 3\n"), Contains("g.toml:2: gait.stpes: unknown key (did you mean 'steps'?"));
}

TEST_CASE("[termination] reads the keys present; ranges name the key", "[episode_tables]") {
  const Termination t = termination("walk_to_end = false\nhold_time = 0\n");
  CHECK_FALSE(t.walk_to_end);
  CHECK(t.hold_time == 0.0);
  CHECK(t.settle_time == Termination{}.settle_time);
  CHECK(t.max_time == Termination{}.max_time);
  const Termination u = termination("settle_time = 0.3\ndcm_error_bound = 1\nmax_time = 3600\n");
  CHECK(u.settle_time == 0.3);
  CHECK(u.dcm_error_bound == 1.0);
  CHECK(u.max_time == 3600.0);
  const auto error_of = [](const std::string& body) { return input_error_message([&] { termination(body); }); };
  CHECK_THAT(error_of("dcm_error_bound = 0\n"), Contains("t.toml:2: termination.dcm_error_bound: 0 is out of range"));
  CHECK_THAT(error_of("max_time = 0\n"), Contains("termination.max_time: 0 is out of range"));
  CHECK_THAT(error_of("walk_to_end = 1\n"), Contains("termination.walk_to_end: expected a boolean"));
}

TEST_CASE("a number of steps that is not whole is refused", "[episode_tables]") {
  CHECK_THROWS_AS(gait("steps = 2.5\n"), dcmstress::InputError);
}

TEST_CASE("the gait numbers a campaign may vary: their keys, ranges and setter; skipped when varying",
          "[episode_tables]") {
  REQUIRE(kGaitNumbers.size() == 5);
  for (const GaitNumberKey& n : kGaitNumbers)
    CHECK(std::find(kGaitKeys.begin(), kGaitKeys.end(), n.key) != kGaitKeys.end());
  CHECK(kGaitNumbers[2].key == "turn_deg");
  CHECK(kGaitNumbers[2].upper == 45.0);
  EpisodeSpec s;
  set_gait_number(s, GaitNumber::StepLength, -0.3);
  set_gait_number(s, GaitNumber::StepLateral, 0.1);
  set_gait_number(s, GaitNumber::TurnDeg, 30);
  set_gait_number(s, GaitNumber::TSs, 0.7);
  set_gait_number(s, GaitNumber::TDs, 0.2);
  CHECK(s.gait.step_length == -0.3);
  CHECK(s.gait.step_lateral == 0.1);
  CHECK(s.gait.turn == Approx(std::numbers::pi / 6));
  CHECK(s.t_ss == 0.7);
  CHECK(s.t_ds == 0.2);

  const toml::table document =
      dcmstress::io::parse_toml("[gait]\nsteps = 3\nt_ss = [0.4, 0.5]\nt_ds = { start = 0.1, stop = 0.2, step = 0.1 }\n"
                                "step_length = 0.2\n",
                                "g.toml");
  StrictTomlTable root(document, "g.toml", "", {"gait"});
  EpisodeSpec skipped;
  read_gait(root.table("gait", kGaitKeys), skipped, true);
  CHECK(skipped.gait.steps == 3);
  CHECK(skipped.gait.step_length == 0.2);
  CHECK(skipped.t_ss == EpisodeSpec{}.t_ss);
  CHECK(skipped.t_ds == EpisodeSpec{}.t_ds);
  CHECK_THAT(input_error_message([&] { read_gait(root.table("gait", kGaitKeys), skipped); }),
             Contains("g.toml:3: gait.t_ss: expected a number"));
}
