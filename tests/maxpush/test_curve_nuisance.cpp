// [max_push.nuisance]: parsed in column order with the campaign files'
// distribution syntax; bad tables refused naming file, line and key (what
// cannot be a nuisance says why, an unknown key lists the allowed ones, a
// bisection takes none); the draws are a function of (seed, search, trial,
// name), within their ranges, and leave the offset jitter's draws and each
// other's as they were; the episode carries them; a range that would put a
// timing outside its phase is refused at load time at the nuisance's line;
// campaign.json names the distributions only when there are any.

#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <variant>

#include "../input_error_message.hpp"
#include "dcmstress/maxpush/curve_runner.hpp"
#include "dcmstress/maxpush/max_push_output.hpp"
#include "dcmstress/maxpush/max_push_toml.hpp"
#include "dcmstress/test/toro.hpp"

using Catch::Matchers::Contains;
using namespace dcmstress::maxpush;
using dcmstress::test::input_error_message;

namespace {

// Lines 1-8 up to [max_push], then method on line 9: a nuisance key of text given after it is on line 10 or later.
const std::string kCurve =
    "seed = 7\nstrategies = [\"ankle\"]\n[gait]\nsteps = 6\n[push]\nstep = 3\ndirection_deg = [0, 180]\n"
    "[max_push]\nmethod = \"curve\"\n";

MaxPushSpec parse(const std::string& text) { return parse_max_push_spec(text, "n.toml"); }

std::string error_of(const std::string& text) {
  return input_error_message([&] { parse(text); });
}

const std::string kDuration =
    "[max_push.nuisance]\npush.duration = { distribution = \"uniform\", min = 0.08, max = 0.12 }\n";
const std::string kStepLength =
    "gait.step_length = { distribution = \"normal\", mean = 0.15, sd = 0.02, min = 0.1, max = 0.2 }\n";

}  // namespace

TEST_CASE("nuisances: read in column order whatever the file's order", "[curve_nuisance]") {
  const MaxPushSpec plain = parse(kCurve);
  CHECK(plain.nuisances.empty());
  CHECK_THAT(resolved_max_push_json(plain), !Contains("nuisance"));

  const MaxPushSpec spec = parse(kCurve + "[max_push.nuisance]\n" + kStepLength +
                                 "push.duration = { distribution = \"uniform\", min = 0.08, max = 0.12 }\n"
                                 "push.direction_deg = { distribution = \"uniform\", min = -10, max = 10 }\n");
  REQUIRE(spec.nuisances.size() == 3);
  CHECK(spec.nuisances[0].name == "push.direction_deg");
  CHECK(spec.nuisances[1].name == "push.duration");
  CHECK(spec.nuisances[2].name == "gait.step_length");
  CHECK(spec.nuisances[2].gait == dcmstress::episode::GaitNumber::StepLength);
  CHECK(spec.nuisances[1].where == "n.toml:12: max_push.nuisance.push.duration");
  const auto& normal = std::get<dcmstress::campaign::Normal>(spec.nuisances[2].source);
  CHECK(normal.mean == 0.15);
  CHECK(normal.sd == 0.02);
  CHECK(nuisance_text(spec.nuisances[1]) == "push.duration uniform on [0.08, 0.12] s");
  CHECK(nuisance_text(spec.nuisances[2]) == "gait.step_length normal (mean 0.15, sd 0.02) within [0.1, 0.2] m");
  CHECK(nuisance_names(spec) == std::vector<std::string>{"push.direction_deg", "push.duration", "gait.step_length"});
  CHECK_THAT(resolved_max_push_json(spec), Contains("\"nuisance\": ["));
  CHECK_THAT(resolved_max_push_json(spec), Contains("\"name\": \"gait.step_length\""));
  // The same as a table of its own.
  CHECK(parse(kCurve + "[max_push.nuisance.push]\nduration = { distribution = \"uniform\", min = 0.08, max = 0.12 }\n")
            .nuisances.front()
            .name == "push.duration");
}

TEST_CASE("nuisances: bad tables name file, line and key", "[curve_nuisance]") {
  CHECK_THAT(error_of(kCurve.substr(0, kCurve.find("method")) + kDuration),
             Contains("n.toml:9: max_push.nuisance: only with method = \"curve\""));
  CHECK_THAT(error_of(kCurve +
                      "[max_push.nuisance]\npush.impulse = { distribution = \"uniform\", min = 1, max = 2 }\n"),
             Contains("n.toml:11: max_push.nuisance.push.impulse: max-push searches the impulse"));
  CHECK_THAT(error_of(kCurve + "[max_push.nuisance]\npush.offset = { distribution = \"uniform\", min = 0, max = 1 }\n"),
             Contains(
                 "n.toml:11: max_push.nuisance.push.offset: the push offset's nuisance is max_push.offset_jitter"));
  CHECK_THAT(error_of(kCurve + "[max_push.nuisance]\npush.step = { distribution = \"uniform\", min = 2, max = 3 }\n"),
             Contains("max_push.nuisance.push.step: the push timing is the search's"));
  CHECK_THAT(error_of(kCurve + "[max_push.nuisance]\npush.point = [0, 0, 0]\n"),
             Contains("n.toml:11: max_push.nuisance.push.point: unknown key (did you mean 'duration'? allowed here: "
                      "direction_deg, duration)"));
  CHECK_THAT(error_of(kCurve + "[max_push.nuisance]\ngait.steps = 4\n"),
             Contains("allowed here: step_length, step_lateral, turn_deg, t_ss, t_ds)"));
  CHECK_THAT(error_of(kCurve +
                      "[max_push.nuisance]\n\"push.duration\" = { distribution = \"uniform\", min = 1, max = 2 }\n"),
             Contains("n.toml:11: max_push.nuisance.push.duration: a quoted name: write it unquoted"));
  CHECK_THAT(error_of(kCurve + "[max_push.nuisance]\nstance = 1\n"),
             Contains("max_push.nuisance.stance: unknown key (did you mean"));
  CHECK_THAT(error_of(kCurve + "[max_push.nuisance]\npush = 3\n"),
             Contains("n.toml:11: max_push.nuisance.push: expected a table of distributions"));
  CHECK_THAT(error_of(kCurve + "nuisance = 3\n"), Contains("n.toml:10: max_push.nuisance: expected a table"));
  CHECK_THAT(error_of(kCurve + "[max_push.nuisance]\npush.duration = 0.1\n"),
             Contains("n.toml:11: max_push.nuisance.push.duration: expected a distribution"));
  CHECK_THAT(error_of(kCurve + "[max_push.nuisance]\npush.duration = { start = 0.1, stop = 0.2, step = 0.05 }\n"),
             Contains("n.toml:11: max_push.nuisance.push.duration.start: unknown key (did you mean"));
  CHECK_THAT(error_of(kCurve +
                      "[max_push.nuisance]\npush.duration = { distribution = \"uniform\", min = -0.1, max = 0.1 }\n"),
             Contains("n.toml:11: max_push.nuisance.push.duration.min"));
  CHECK_THAT(error_of(kCurve +
                      "[max_push.nuisance]\ngait.t_ss = { distribution = \"uniform\", min = 0.05, max = 0.5 }\n"),
             Contains("n.toml:11: max_push.nuisance.gait.t_ss.min"));
  CHECK_THAT(error_of(kCurve + "[max_push.nuisance]\npush.direction_deg = { distribution = \"normal\", mean = 0, "
                               "sd = 5, min = -200, max = 10 }\n"),
             Contains("max_push.nuisance.push.direction_deg.min"));
}

TEST_CASE("nuisance draws: pure, within range, independent of each other and of the offset jitter",
          "[curve_nuisance]") {
  const MaxPushSpec jitter_only = parse(kCurve);
  const MaxPushSpec one = parse(kCurve + kDuration);
  const MaxPushSpec two = parse(kCurve + kDuration + kStepLength);
  REQUIRE(two.nuisances.size() == 2);
  std::set<double> durations;
  for (std::size_t index = 0; index < search_count(two); ++index)
    for (std::size_t trial = 0; trial < 60; ++trial) {
      CHECK(jittered_offset(jitter_only, index, trial) == jittered_offset(two, index, trial));
      const std::vector<double> values = nuisance_values(two, index, trial);
      REQUIRE(values.size() == 2);
      CHECK(values == nuisance_values(two, index, trial));
      CHECK(values[0] == nuisance_values(one, index, trial).front());
      CHECK(values[0] >= 0.08);
      CHECK(values[0] < 0.12);
      CHECK(values[1] >= 0.1);
      CHECK(values[1] <= 0.2);
      durations.insert(values[0]);
      const auto episode = curve_episode(two, index, 20.0, trial);
      CHECK(episode.push->force.duration == values[0]);
      CHECK(episode.gait.step_length == values[1]);
      CHECK(episode.push->force.at.offset == jittered_offset(two, index, trial));
    }
  CHECK(durations.size() == 2 * 60);  // every search and trial a draw of its own
  // Another seed draws otherwise.
  CHECK(nuisance_values(parse("seed = 8\n" + kCurve.substr(9) + kDuration), 0, 0) != nuisance_values(one, 0, 0));
  // A direction is added to the search's.
  const MaxPushSpec turned =
      parse(kCurve + "[max_push.nuisance]\npush.direction_deg = { distribution = \"uniform\", min = -10, max = 10 }\n");
  const double deviation = nuisance_values(turned, 1, 3).front();
  CHECK(std::abs(deviation) <= 10.0);
  CHECK(curve_episode(turned, 1, 20.0, 3).push->force.direction_deg == 180.0 + deviation);
}

TEST_CASE("nuisances: a range that puts a timing outside its phase is refused at load", "[curve_nuisance]") {
  const auto& robot = dcmstress::test::toro_assets();
  const std::string sampled = kCurve + "ss_phases = 2\n";  // SS offsets 0.125 and 0.375 s of T_SS 0.5 s
  CHECK_NOTHROW(validate_max_push(
      parse(sampled + "[max_push.nuisance]\ngait.t_ss = { distribution = \"uniform\", min = 0.4, max = 0.6 }\n"), robot,
      "n.toml"));
  CHECK_THAT(input_error_message([&] {
               validate_max_push(parse(sampled + "[max_push.nuisance]\ngait.t_ss = { distribution = \"uniform\", "
                                                 "min = 0.35, max = 0.6 }\n"),
                                 robot, "n.toml");
             }),
             Contains("n.toml:12: max_push.nuisance.gait.t_ss: at 0.35 s, the sampled timing (step 3 SS offset 0.375 "
                      "s) jittered by -+0.005 s: push.at: 0.37 s into the phase is outside [0, 0.35) s"));
  // The jitter alone stays within the phase.
  CHECK_THAT(input_error_message([&] {
               validate_max_push(parse(sampled + "offset_jitter = 0.01\n[max_push.nuisance]\ngait.t_ss = { "
                                                 "distribution = \"uniform\", min = 0.38, max = 0.6 }\n"),
                                 robot, "n.toml");
             }),
             Contains("max_push.nuisance.gait.t_ss: at 0.38 s"));
}
