// `mpirun -n N dcmstress run` on the small campaigns of test_cli_run.cpp:
// the result files equal those of -j 1 without shared prefixes, -j 2 and
// two merged shards (ranks share prefixes, each on its own trunks); an
// injected failure on any rank is recorded as error; an MPI run stopped
// with SIGUSR2 and a journal cut short are completed by --resume under
// mpirun.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_run_helpers.hpp"

using Catch::Matchers::Contains;
using namespace dcmstress::test;
namespace fs = std::filesystem;

namespace {

/// `mpirun -n RANKS dcmstress run FILE --out OUT -q FLAGS` as a shell command line (we may run as root).
std::string mpirun_command(int ranks, const std::string& file, const fs::path& out, const std::string& flags) {
  return shell_quote(MPIRUN) + " --allow-run-as-root --oversubscribe -n " + std::to_string(ranks) + " " +
         shell_quote(dcmstress_exe()) + " run " + shell_quote(file) + " --out " + shell_quote(out) + " -q " + flags;
}

/// Runs the campaign under mpirun; requires success.
void mpirun_ok(int ranks, const std::string& file, const fs::path& out, const std::string& flags) {
  const auto r = run_shell(mpirun_command(ranks, file, out, flags));
  INFO(r.err);
  REQUIRE(r.status == 0);
}

}  // namespace

TEST_CASE("-j 1, -j 2, two merged shards and mpirun -n 2 give byte-identical results", "[cli][campaign][mpi]") {
  const std::string file = write_file("small.toml", kCampaign);
  const fs::path one = scratch_dir() / "j1", two = scratch_dir() / "j2", mpi = scratch_dir() / "mpi";
  run_ok(file, one, "-j 1 --no-shared-prefix");
  run_ok(file, two, "-j 2");
  mpirun_ok(2, file, mpi, "-j 1");
  require_same_results(one, two);
  require_same_results(one, mpi);
  CHECK(count_lines(mpi / "journal.csv") == 9);
  CHECK_THAT(read_file(mpi / "manifest.json"), Contains("\"ranks\": 2"));

  // Shards, one of them under MPI with two threads on each rank.
  const fs::path s0 = scratch_dir() / "shard0", s1 = scratch_dir() / "shard1", merged = scratch_dir() / "merged";
  run_ok(file, s0, "-j 1 --shard 0/2");
  mpirun_ok(2, file, s1, "-j 2 --shard 1/2");
  CHECK(count_lines(s1 / "episodes.csv") == 5);
  const auto m = run_cli("merge " + shell_quote(s0) + " " + shell_quote(s1) + " --out " + shell_quote(merged));
  INFO(m.err);
  REQUIRE(m.status == 0);
  require_same_results(one, merged);
}

TEST_CASE("under mpirun an injected failure is recorded as error and bad input exits with status 2",
          "[cli][campaign][mpi]") {
  const std::string file = write_file("small.toml", kCampaign);
  const fs::path failed = scratch_dir() / "failed";
  mpirun_ok(2, file, failed, "--inject-failure 3");
  CHECK(count_lines(failed / "episodes.csv") == 9);
  CHECK_THAT(read_file(failed / "episodes.csv"),
             Contains(
                 "\n3,ankle+stepping,bullet,1,SS,0.13782720117782277,90,26,0.1,error,injected failure (test hook),"));
  CHECK_THAT(read_file(failed / "summary.json"), Contains("\"errors\": 1"));

  const auto exists = run_shell(mpirun_command(2, file, failed, ""));
  CHECK(exists.status != 0);
  CHECK_THAT(exists.err, Contains("holds results of this campaign (--resume to continue them"));
  const std::string bad = write_file("bad.toml", kCampaign + "[tabel]\n");
  const auto rejected = run_shell(mpirun_command(2, bad, scratch_dir() / "bad-out", ""));
  CHECK(rejected.status != 0);
  CHECK_THAT(rejected.err, Contains("tabel: unknown key"));
  CHECK_FALSE(fs::exists(scratch_dir() / "bad-out"));
}

TEST_CASE("an MPI run stopped with SIGUSR2 and a journal cut short are completed by --resume under mpirun",
          "[cli][campaign][mpi]") {
  const std::string file = write_file("longer.toml", kLonger);
  const fs::path whole = scratch_dir() / "whole", stopped = scratch_dir() / "stopped", cut = scratch_dir() / "cut";
  run_ok(file, whole, "-j 2");

  // SIGUSR2, which mpirun forwards to every rank: running episodes finish, rank 0 exits with 130.
  CHECK(interrupt_run(mpirun_command(2, file, stopped, "-j 1"), stopped, 3, SIGUSR2) == 130);
  REQUIRE_FALSE(fs::exists(stopped / "episodes.csv"));
  CHECK_THAT(read_file(stopped / "manifest.json"), Contains("\"interrupted\": true"));
  const std::size_t kept = count_lines(stopped / "journal.csv") - 1;
  CHECK(kept >= 3);
  CHECK(kept < 18);
  const auto resumed = run_shell(mpirun_command(2, file, stopped, "--resume"));
  INFO(resumed.err);
  REQUIRE(resumed.status == 0);
  CHECK_THAT(resumed.out, Contains("(18 episodes, " + std::to_string(18 - kept) + " run now)"));
  require_same_results(whole, stopped);

  // The whole run's journal cut to 5 rows and a torn one, as a kill -9 leaves it.
  fs::create_directories(cut);
  for (const char* name : {"campaign.toml", "campaign.json", "manifest.json"}) fs::copy_file(whole / name, cut / name);
  std::istringstream journal(read_file(whole / "journal.csv"));
  std::ofstream prefix(cut / "journal.csv", std::ios::binary);
  std::string line;
  for (int row = 0; row <= 5 && std::getline(journal, line); ++row) prefix << line << '\n';
  std::getline(journal, line);
  prefix << line.substr(0, line.size() / 2);
  prefix.close();
  const auto completed = run_shell(mpirun_command(2, file, cut, "--resume"));
  INFO(completed.err);
  REQUIRE(completed.status == 0);
  CHECK_THAT(completed.out, Contains("(18 episodes, 13 run now)"));
  require_same_results(whole, cut);
}
