// The recovery-curve journal and its replay: appended trials read back on
// reopening; a bad row refused naming file and line; a journal holding
// every trial of a search replays it with no episode run (the runner asks
// trial by trial and finds each journalled), and a journalled impulse the
// design does not ask for, or an offset or nuisance value the campaign does
// not draw, is refused as another campaign's journal; the jittered offsets
// are within -+ the jitter and depend on (seed, search, trial) alone; a
// column per nuisance, and a journal of other columns refused.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <variant>
#include <vector>

#include "../input_error_message.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/io/csv_fields.hpp"
#include "dcmstress/maxpush/curve_journal.hpp"
#include "dcmstress/maxpush/curve_runner.hpp"
#include "dcmstress/maxpush/max_push_toml.hpp"
#include "dcmstress/test/cli_runner.hpp"
#include "dcmstress/test/toro.hpp"

using Catch::Matchers::Contains;
using namespace dcmstress::maxpush;
using dcmstress::episode::Outcome;
using dcmstress::test::input_error_message;
using dcmstress::test::scratch_dir;
namespace fs = std::filesystem;

namespace {

// One search: bisection of [4, 36] to 16 N s (4, 36, 20), then 1 round of 2 impulses x 1 replica.
const MaxPushSpec& spec() {
  static const MaxPushSpec s = parse_max_push_spec(
      "stand_time = 0.5\nstrategies = [\"ankle\"]\nseed = 9\n[gait]\nsteps = 3\n[push]\nstep = 1\ndirection_deg = 90\n"
      "[max_push]\nmin = 4\nmax = 36\ntolerance = 16\nmethod = \"curve\"\nrounds = 1\nlevels = 2\nreplicas = 1\n",
      "c.toml");
  return s;
}

fs::path fresh_file(const std::string& name) {
  const fs::path file = scratch_dir() / name;
  fs::remove(file);
  return file;
}

}  // namespace

TEST_CASE("curve journal: rows read back, bad rows refused", "[curve_journal]") {
  const fs::path file = fresh_file("curve_journal.csv");
  {
    CurveJournal journal(file, 2);
    journal.append({1, 3, 20.5, 0.0512, Outcome::Fell, "pelvis, low", {}});
    journal.append({0, 0, 4, 0.048, Outcome::Recovered, "walk_completed", {}});
  }
  const CurveJournal again(file, 2);
  REQUIRE(again.previous().size() == 2);
  CHECK(again.previous()[0].search == 1);
  CHECK(again.previous()[0].trial == 3);
  CHECK(again.previous()[0].impulse == 20.5);
  CHECK(again.previous()[0].offset == 0.0512);
  CHECK(again.previous()[0].outcome == Outcome::Fell);
  CHECK(again.previous()[0].reason == "pelvis  low");
  const fs::path bad = fresh_file("bad_curve_journal.csv");
  std::ofstream(bad) << "search,trial,impulse,offset,outcome,reason\n2,0,4,0.05,fell,x\n";
  CHECK_THAT(input_error_message([&] { const CurveJournal j(bad, 2); }),
             Contains("bad_curve_journal.csv:2: not a row of this recovery-curve search's journal"));
}

TEST_CASE("jittered offsets: within the jitter, a function of seed, search and trial", "[curve_journal]") {
  const double offset = spec().timings.front().at.offset;
  for (std::size_t trial = 0; trial < 50; ++trial) {
    const double o = jittered_offset(spec(), 0, trial);
    CHECK(std::abs(o - offset) <= spec().curve.offset_jitter);
    CHECK(o == jittered_offset(spec(), 0, trial));
    CHECK(curve_episode(spec(), 0, 12.0, trial).push->force.at.offset == o);
    CHECK(curve_episode(spec(), 0, 12.0, trial).push->force.impulse == 12.0);
  }
  CHECK(jittered_offset(spec(), 0, 0) != jittered_offset(spec(), 0, 1));
}

TEST_CASE("nuisance columns: written after offset, read back, other columns refused", "[curve_journal]") {
  const fs::path file = fresh_file("nuisance_curve_journal.csv");
  const std::vector<std::string> names{"push.duration", "gait.t_ss"};
  {
    CurveJournal journal(file, 2, names);
    journal.append({1, 3, 20.5, 0.0512, Outcome::Fell, "pelvis_low", {0.1 + 0.2, 0.45}});
  }
  std::ifstream in(file);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  CHECK(header == "search,trial,impulse,offset,push.duration,gait.t_ss,outcome,reason");
  CHECK(row == "1,3,20.5,0.0512,0.30000000000000004,0.45,fell,pelvis_low");
  const CurveJournal again(file, 2, names);
  REQUIRE(again.previous().size() == 1);
  CHECK(again.previous()[0].nuisance == std::vector<double>{0.1 + 0.2, 0.45});
  CHECK(again.previous()[0].outcome == Outcome::Fell);
  CHECK(again.previous()[0].reason == "pelvis_low");
  CHECK_THAT(input_error_message([&] { const CurveJournal j(file, 2); }),
             Contains("nuisance_curve_journal.csv:1: not a recovery-curve journal with the columns "
                      "search,trial,impulse,offset,outcome,reason"));
  const fs::path bad = fresh_file("bad_nuisance_curve_journal.csv");
  std::ofstream(bad) << "search,trial,impulse,offset,push.duration,outcome,reason\n0,0,4,0.05,x,fell,y\n";
  CHECK_THAT(input_error_message([&] { const CurveJournal j(bad, 2, {"push.duration"}); }),
             Contains("bad_nuisance_curve_journal.csv:2: 'x' is not a drawn value"));
}

TEST_CASE("a journal holding every trial replays the search and runs no episode", "[curve_journal]") {
  // 4 recovers, 36 and 20 fall: bracket [4, 20], centre 12, half-width the tolerance 16: impulses 4 (12 - 16
  // kept within the range) and 28. Each trial at its jittered offset.
  const auto at = [](std::size_t trial) { return jittered_offset(spec(), 0, trial); };
  const std::vector<CurveRecord> trials{{0, 0, 4, at(0), Outcome::Recovered, "walk_completed", {}},
                                        {0, 1, 36, at(1), Outcome::Fell, "pelvis_low", {}},
                                        {0, 2, 20, at(2), Outcome::Fell, "pelvis_low", {}},
                                        {0, 3, 4, at(3), Outcome::Recovered, "walk_completed", {}},
                                        {0, 4, 28, at(4), Outcome::Error, "boom", {}}};
  const fs::path file = fresh_file("complete_curve_journal.csv");
  {
    CurveJournal journal(file, 1);
    for (const CurveRecord& t : trials) journal.append(t);
  }
  CurveJournal journal(file, 1);
  const CurveReport report = run_curves(dcmstress::test::toro_assets(), spec(), journal, {});
  CHECK(report.episodes_run == 0);
  REQUIRE(report.complete());
  const CurveRow& row = report.rows.front();
  CHECK(row.errors == 1);
  REQUIRE(row.result.trials.size() == 5);
  CHECK(row.result.trials[3].impulse == 4.0);
  CHECK(row.result.trials[4].impulse == 28.0);
  CHECK_FALSE(row.result.trials[4].recovered);  // the error counts as a fall
  CHECK(row.result.fit.censoring == dcmstress::stats::CurveCensoring::Separated);

  // The same rows with trial 3 at another impulse: not this campaign's journal.
  const fs::path foreign = fresh_file("foreign_curve_journal.csv");
  {
    CurveJournal j(foreign, 1);
    for (CurveRecord t : trials) {
      if (t.trial == 3) t.impulse = 10.0;
      j.append(t);
    }
  }
  CurveJournal other(foreign, 1);
  CHECK_THROWS_WITH(run_curves(dcmstress::test::toro_assets(), spec(), other, {}),
                    Contains("search 0 trial 3 was run at 10 N s, this campaign's design asks for 4 N s"));

  // Trial 2 at another offset: drawn with another seed or jitter.
  const fs::path shifted = fresh_file("shifted_curve_journal.csv");
  {
    CurveJournal j(shifted, 1);
    for (CurveRecord t : trials) {
      if (t.trial == 2) t.offset = 0.05;
      j.append(t);
    }
  }
  CurveJournal moved(shifted, 1);
  CHECK_THROWS_WITH(run_curves(dcmstress::test::toro_assets(), spec(), moved, {}),
                    Contains("search 0 trial 2 was run with the push offset 0.05 s, this campaign draws " +
                             dcmstress::io::round_trip_text(at(2)) + " s: not this campaign's journal"));
}

TEST_CASE("a journal with nuisance draws replays them and refuses a value the campaign does not draw",
          "[curve_journal]") {
  MaxPushSpec drawn = parse_max_push_spec(
      "stand_time = 0.5\nstrategies = [\"ankle\"]\nseed = 9\n[gait]\nsteps = 3\n[push]\nstep = 1\n"
      "direction_deg = 90\n[max_push]\nmin = 4\nmax = 36\ntolerance = 16\nmethod = \"curve\"\nrounds = 1\n"
      "levels = 2\nreplicas = 1\n[max_push.nuisance]\n"
      "push.duration = { distribution = \"uniform\", min = 0.08, max = 0.12 }\n",
      "c.toml");
  const std::vector<double> impulses{4, 36, 20, 4, 28};
  const std::vector<bool> recovered{true, false, false, true, false};
  const fs::path file = fresh_file("drawn_curve_journal.csv");
  {
    CurveJournal journal(file, 1, nuisance_names(drawn));
    for (std::size_t k = 0; k < impulses.size(); ++k)
      journal.append({0, k, impulses[k], jittered_offset(drawn, 0, k),
                      recovered[k] ? Outcome::Recovered : Outcome::Fell, "r", nuisance_values(drawn, 0, k)});
  }
  CurveJournal journal(file, 1, nuisance_names(drawn));
  const CurveReport report = run_curves(dcmstress::test::toro_assets(), drawn, journal, {});
  CHECK(report.episodes_run == 0);
  CHECK(report.complete());

  // The campaign's duration range changed: its draws are not the journal's.
  std::get<dcmstress::campaign::Uniform>(drawn.nuisances.front().source).max = 0.13;
  CurveJournal again(file, 1, nuisance_names(drawn));
  CHECK_THROWS_WITH(run_curves(dcmstress::test::toro_assets(), drawn, again, {}),
                    Contains("search 0 trial 0 was run with push.duration = " +
                             dcmstress::io::round_trip_text(journal.previous().front().nuisance.front()) + " s"));
}
