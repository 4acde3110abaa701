// Output folders under misuse, through the CLI on a small real campaign: a
// second run into a folder a run is using is exit status 2 naming the
// holder's pid, and the first finishes with one row per episode; a run
// killed with -9 leaves no stuck lock.

#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <string>

#include "cli_run_helpers.hpp"

using Catch::Matchers::Contains;
using namespace dcmstress::test;
namespace fs = std::filesystem;

namespace {

std::string run_args(const std::string& file, const fs::path& out, const std::string& flags = "") {
  return "run " + shell_quote(file) + " --out " + shell_quote(out) + " -q -j 1 " + flags;
}

}  // namespace

TEST_CASE("a second run into a folder in use is refused naming the holder's pid", "[cli][campaign]") {
  const std::string file = write_file("longer.toml", kLonger);
  const fs::path out = scratch_dir() / "locked";
  const std::string first = cli_command(run_args(file, out));
  const std::string second = cli_command(run_args(file, out, "--resume"));
  const std::string lock = shell_quote(out / ".dcmstress.lock");
  const auto r = run_shell(first + " & pid=$!; for i in $(seq 1 3000); do [ -s " + lock +
                           " ] && break; sleep 0.01; done; echo \"pid=$pid\"; " + second +
                           "; echo \"second=$?\"; wait $pid; echo \"first=$?\"");
  INFO(r.out << r.err);
  CHECK_THAT(r.out, Contains("second=2") && Contains("first=0"));
  const std::string pid = r.out.substr(r.out.find("pid=") + 4, r.out.find('\n') - r.out.find("pid=") - 4);
  CHECK_THAT(r.err, Contains("in use by another dcmstress process (pid " + pid + ","));
  CHECK(count_lines(out / "journal.csv") == 19);
  CHECK(count_lines(out / "episodes.csv") == 19);
  CHECK(!fs::exists(out / ".dcmstress.lock"));  // removed by the holder as it ended

  // kill -9 leaves the lock file behind, but not the lock: --resume goes on.
  const fs::path killed = scratch_dir() / "killed-lock";
  interrupt_run(cli_command(run_args(file, killed)), killed, 2, SIGKILL);
  CHECK(fs::exists(killed / ".dcmstress.lock"));
  run_ok(file, killed, "-j 2 --resume");
  CHECK(count_lines(killed / "episodes.csv") == 19);
}
