// Shared prefixes in `dcmstress run` (label campaign): a campaign with every
// random form (uniform and normal draws, lists, grids), pushes in single and
// double support, a swing-foot disturbance, two gaits and two strategies
// gives byte-identical results with and without sharing, at -j 1 and -j 2,
// over two merged shards, after kill -9 and --resume, and with an injected
// failure; the manifest says whether prefixes were shared.

#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <string>

#include "cli_run_helpers.hpp"

using Catch::Matchers::Contains;
using namespace dcmstress::test;
namespace fs = std::filesystem;

namespace {

/// 32 episodes: 2 gaits x 2 steps x 2 phases x 2 directions x 2 strategies.
const std::string kEveryForm =
    "strategies = [\"ankle\", \"ankle+stepping\"]\nseed = 16\n"
    "[gait]\nsteps = 3\nt_ss = [0.45, 0.5]\n"
    "[push]\nstep = [1, 2]\nphase = [\"SS\", \"DS\"]\n"
    "offset = { distribution = \"uniform\", min = 0.0, max = 0.09 }\n"
    "direction_deg = { start = 90, stop = 180, step = 90 }\n"
    "impulse = { distribution = \"normal\", mean = 18, sd = 6, min = 8, max = 30 }\n"
    "[swing_disturbance]\nstep = 2\noffset = { distribution = \"uniform\", min = 0.0, max = 0.2 }\n"
    "direction_deg = 180\nimpulse = 6\n"
    "[termination]\nsettle_time = 0.3\n[table]\nx = \"push.direction_deg\"\ny = \"push.step\"\n";

std::string run_line(const std::string& file, const fs::path& out, const std::string& flags) {
  return shell_quote(dcmstress_exe()) + " run " + shell_quote(file) + " --out " + shell_quote(out) + " -q " + flags;
}

}  // namespace

TEST_CASE("shared prefixes give the results of unshared runs, whatever the parallelism", "[cli][campaign]") {
  const std::string file = write_file("every-form.toml", kEveryForm);
  const fs::path alone = scratch_dir() / "alone";
  run_ok(file, alone, "-j 2 --no-shared-prefix");
  CHECK(count_lines(alone / "episodes.csv") == 33);
  CHECK_THAT(read_file(alone / "manifest.json"), Contains("\"shared_prefix\": false"));

  for (const char* jobs : {"-j 1", "-j 2"}) {
    INFO(jobs);
    const fs::path shared = scratch_dir() / (std::string("shared") + jobs);
    run_ok(file, shared, jobs);
    CHECK_THAT(read_file(shared / "manifest.json"), Contains("\"shared_prefix\": true"));
    require_same_results(alone, shared);
    require_same_files(alone, shared, {"indicators.csv"});
  }

  const fs::path s0 = scratch_dir() / "s0", s1 = scratch_dir() / "s1", merged = scratch_dir() / "merged";
  run_ok(file, s0, "-j 2 --shard 0/2");
  run_ok(file, s1, "-j 1 --shard 1/2");
  const auto m = run_cli("merge " + shell_quote(s0) + " " + shell_quote(s1) + " --out " + shell_quote(merged));
  INFO(m.err);
  REQUIRE(m.status == 0);
  require_same_results(alone, merged);

  const fs::path killed = scratch_dir() / "killed";
  interrupt_run(run_line(file, killed, "-j 2"), killed, 6, SIGKILL);
  REQUIRE_FALSE(fs::exists(killed / "episodes.csv"));
  REQUIRE(count_lines(killed / "journal.csv") < 33);
  run_ok(file, killed, "-j 2 --resume");
  require_same_results(alone, killed);
}

TEST_CASE("an injected failure in a shared prefix is the same error row as without sharing", "[cli][campaign]") {
  const std::string file = write_file("every-form.toml", kEveryForm);
  const fs::path alone = scratch_dir() / "failed-alone", shared = scratch_dir() / "failed-shared";
  run_ok(file, alone, "-j 2 --no-shared-prefix --inject-failure 9");
  run_ok(file, shared, "-j 2 --inject-failure 9");
  CHECK_THAT(read_file(shared / "episodes.csv"), Contains("\n9,ankle+stepping,bullet,"));
  CHECK_THAT(read_file(shared / "episodes.csv"), Contains(",error,injected failure (test hook),"));
  require_same_results(alone, shared);
}
