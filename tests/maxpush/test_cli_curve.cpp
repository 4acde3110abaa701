// `dcmstress max-push` with method = "curve" on a tiny real search (3-step
// walk, 2 strategies x 1 direction, a coarse bisection and one round of 2
// impulses): -j 1, -j 2 and a run without shared prefixes give byte-identical results; Ctrl-C (status 130)
// then --resume gives them too, also with nuisance draws (their columns in
// the journal, their distributions in the report); bad curve keys exit with
// status 2 naming the key and write nothing.

#include <catch2/catch.hpp>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "dcmstress/test/cli_runner.hpp"
#include "dcmstress/test/same_files.hpp"

using Catch::Matchers::Contains;
using namespace dcmstress::test;
namespace fs = std::filesystem;

namespace {

const std::string kCurve =
    "stand_time = 0.5\nstrategies = [\"ankle\", \"ankle+stepping\"]\nseed = 3\n[gait]\nsteps = 3\n[push]\nstep = 1\n"
    "direction_deg = 180\n[termination]\nsettle_time = 0.3\n[max_push]\nmin = 4\nmax = 36\ntolerance = 16\n"
    "method = \"curve\"\nrounds = 1\nlevels = 2\nreplicas = 1\n";

void require_same_results(const fs::path& a, const fs::path& b) {
  require_same_files(a, b,
                     {"curves.csv", "curve_ratios.csv", "curve_summary.json", "report.md", "curves.svg",
                      "curve_ankle_180deg.svg", "curve_ankle+stepping_180deg.svg"});
}

/// A journal's lines in sorted order (its rows are in completion order).
std::vector<std::string> sorted_lines(const fs::path& file) {
  std::vector<std::string> lines;
  std::istringstream in(read_file(file));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::sort(lines.begin(), lines.end());
  return lines;
}

void curve_ok(const std::string& file, const fs::path& out, const std::string& flags) {
  const auto r = run_cli("max-push " + shell_quote(file) + " --out " + shell_quote(out) + " -q " + flags);
  INFO(r.err);
  REQUIRE(r.status == 0);
}

}  // namespace

TEST_CASE("max-push curve: -j 1, -j 2 and Ctrl-C then --resume give byte-identical results", "[cli][campaign]") {
  const std::string file = write_file("curve.toml", kCurve);
  const fs::path one = scratch_dir() / "c1", two = scratch_dir() / "c2";
  curve_ok(file, one, "-j 1");
  curve_ok(file, two, "-j 2");
  require_same_results(one, two);
  const fs::path alone = scratch_dir() / "c-alone";
  curve_ok(file, alone, "-j 1 --no-shared-prefix");
  require_same_results(one, alone);
  const std::string csv = read_file(one / "curves.csv");
  CHECK(csv.starts_with("strategy,engine,direction_deg,step,support,offset,campaign_timing,episodes,errors,levels,"
                        "falls,censored,flag,j10,"));
  CHECK_THAT(csv, Contains("\nankle,bullet,180,1,SS,0.05,1,5,0,"));
  CHECK_THAT(read_file(one / "curve_ratios.csv"), Contains("\nankle+stepping,ankle,bullet,180,1,SS,0.05,"));
  CHECK_THAT(read_file(one / "report.md"), Contains(" episodes on bullet, seed 3."));
  CHECK_THAT(read_file(one / "report.md"), Contains("| direction [deg] | J50 [95 %] | J10 [95 %] | J90 [95 %] |"));
  CHECK_THAT(read_file(one / "campaign.json"), Contains("\"method\": \"curve\""));
  CHECK_FALSE(fs::exists(one / "max_push_journal.csv"));
  // 5 episodes a search: 4, 36, 20 (the bracket is 16 wide), then 2 impulses.
  CHECK(count_lines(one / "curve_journal.csv") == 1 + 10);

  const fs::path stopped = scratch_dir() / "c-stopped";
  const auto interrupted = run_shell_interrupted(shell_quote(dcmstress_exe()) + " max-push " + shell_quote(file) +
                                                     " --out " + shell_quote(stopped) + " -q -j 1",
                                                 has_lines(stopped / "curve_journal.csv", 4), SIGINT);
  CHECK(interrupted.status == 130);
  REQUIRE_FALSE(fs::exists(stopped / "curves.csv"));
  const std::size_t kept = count_lines(stopped / "curve_journal.csv") - 1;
  CHECK(kept >= 3);
  CHECK(kept < 10);
  const auto resumed =
      run_cli("max-push " + shell_quote(file) + " --out " + shell_quote(stopped) + " -q -j 2 --resume");
  INFO(resumed.err);
  REQUIRE(resumed.status == 0);
  CHECK_THAT(resumed.out, Contains("(2 searches, " + std::to_string(10 - kept) + " episodes run now)"));
  require_same_results(one, stopped);
}

TEST_CASE("max-push curve with nuisances: -j 1, -j 2 and Ctrl-C then --resume give byte-identical files",
          "[cli][campaign]") {
  std::string text = kCurve;
  const auto replace = [&text](const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
  };
  replace("[\"ankle\", \"ankle+stepping\"]", "[\"ankle\"]");
  replace("direction_deg = 180", "direction_deg = [90, 180]");
  text += "[max_push.nuisance]\npush.duration = { distribution = \"uniform\", min = 0.08, max = 0.12 }\n"
          "gait.t_ss = { distribution = \"normal\", mean = 0.5, sd = 0.03, min = 0.45, max = 0.55 }\n";
  const std::string file = write_file("curve-nuisance.toml", text);
  const fs::path one = scratch_dir() / "n1", two = scratch_dir() / "n2";
  curve_ok(file, one, "-j 1");
  curve_ok(file, two, "-j 2");
  const fs::path alone = scratch_dir() / "n-alone";
  curve_ok(file, alone, "-j 2 --no-shared-prefix");
  const auto same = [](const fs::path& a, const fs::path& b) {
    require_same_files(a, b,
                       {"curves.csv", "curve_ratios.csv", "curve_summary.json", "report.md", "curves.svg",
                        "curve_ankle_90deg.svg", "curve_ankle_180deg.svg", "campaign.json"});
    CHECK(sorted_lines(a / "curve_journal.csv") == sorted_lines(b / "curve_journal.csv"));
  };
  same(one, two);
  same(one, alone);
  const std::string journal = read_file(one / "curve_journal.csv");
  CHECK(journal.starts_with("search,trial,impulse,offset,push.duration,gait.t_ss,outcome,reason\n0,0,4,"));
  CHECK(count_lines(one / "curve_journal.csv") == 1 + 10);
  CHECK_THAT(read_file(one / "report.md"),
             Contains("; and drawn for every episode (a column each in curve_journal.csv): push.duration uniform on "
                      "[0.08, 0.12] s; gait.t_ss normal (mean 0.5, sd 0.03) within [0.45, 0.55] s. "));
  CHECK_THAT(read_file(one / "curve_summary.json"), Contains("\"nuisance\": ["));

  const fs::path stopped = scratch_dir() / "n-stopped";
  const auto interrupted = run_shell_interrupted(shell_quote(dcmstress_exe()) + " max-push " + shell_quote(file) +
                                                     " --out " + shell_quote(stopped) + " -q -j 1",
                                                 has_lines(stopped / "curve_journal.csv", 4), SIGINT);
  CHECK(interrupted.status == 130);
  REQUIRE_FALSE(fs::exists(stopped / "curves.csv"));
  const auto resumed =
      run_cli("max-push " + shell_quote(file) + " --out " + shell_quote(stopped) + " -q -j 2 --resume");
  INFO(resumed.err);
  REQUIRE(resumed.status == 0);
  same(one, stopped);
}

TEST_CASE("max-push curve: bad curve keys exit with status 2 naming the key", "[cli][campaign]") {
  const auto rejects = [](const std::string& text, const std::string& message) {
    const std::string file = write_file("bad-curve.toml", text);
    const fs::path out = scratch_dir() / "bad-curve-out";
    const auto r = run_cli("max-push " + shell_quote(file) + " --out " + shell_quote(out) + " -q");
    INFO(text);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Contains(message));
    CHECK_FALSE(fs::exists(out));
  };
  const auto replaced = [](const std::string& from, const std::string& to) {
    std::string text = kCurve;
    return text.replace(text.find(from), from.size(), to);
  };
  rejects(replaced("\"curve\"", "\"curvy\""),
          "bad-curve.toml:15: max_push.method: 'curvy' is not a method (allowed: bisection, curve)");
  rejects(replaced("method = \"curve\"\n", ""), "bad-curve.toml:15: max_push.rounds: only with method = \"curve\"");
  rejects(replaced("replicas = 1", "replicas = 0"), "bad-curve.toml:18: max_push.replicas");
  rejects(kCurve + "offset_jitter = 0.06\n", "the offset minus the jitter 0.06 s is before the phase starts");
  const std::string duration =
      "[max_push.nuisance]\npush.duration = { distribution = \"uniform\", min = 0, max = 1 }\n";
  rejects(kCurve + duration, "bad-curve.toml:20: max_push.nuisance.push.duration.min: ");
  rejects(replaced("method = \"curve\"\nrounds = 1\nlevels = 2\nreplicas = 1\n", "") + duration,
          "bad-curve.toml:15: max_push.nuisance: only with method = \"curve\"");
}
