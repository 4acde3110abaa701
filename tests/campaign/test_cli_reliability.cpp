// Output folders and journals under misuse, through the CLI on a small real
// campaign: a --resume from a journal with a duplicated row, an altered
// parameter column or a NaN metric is exit status 2 naming journal.csv and
// the line, and changes no file; a second run into a folder a run is using
// is exit status 2 naming the holder's pid, and the first finishes with one
// row per episode; a run killed with -9 leaves no stuck lock.

#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <map>
#include <string>

#include "cli_run_helpers.hpp"

using Catch::Matchers::Contains;
using namespace dcmstress::test;
namespace fs = std::filesystem;

namespace {

std::string run_args(const std::string& file, const fs::path& out, const std::string& flags = "") {
  return "run " + shell_quote(file) + " --out " + shell_quote(out) + " -q -j 1 " + flags;
}

/// Every file of a folder with its content.
std::map<std::string, std::string> contents(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::directory_iterator(folder))
    files[entry.path().filename().string()] = read_file(entry.path());
  return files;
}

/// A campaign run to its end, once per test process.
const fs::path& finished_run() {
  static const fs::path out = [] {
    const fs::path folder = scratch_dir() / "finished";
    run_ok(write_file("small.toml", kCampaign), folder, "-j 2");
    return folder;
  }();
  return out;
}

}  // namespace

TEST_CASE("--resume refuses a duplicated, altered or NaN journal row naming the line, and changes nothing",
          "[cli][campaign]") {
  const fs::path& done = finished_run();
  const std::string journal = read_file(done / "journal.csv");
  const std::size_t first = journal.find('\n') + 1;  // the first row, on line 2
  const std::size_t end = journal.find('\n', first);
  const std::string row = journal.substr(first, end - first + 1);
  // The journal with field k of its first row replaced (columns: index, strategy, 6 push parameters, metrics).
  const auto with_field = [&](std::size_t k, const std::string& text) {
    std::size_t start = first;
    for (std::size_t c = 0; c < k; ++c) start = journal.find(',', start) + 1;
    std::string changed = journal;
    return changed.replace(start, journal.find(',', start) - start, text);
  };
  struct Case {
    std::string name, journal, message;
  };
  const Case c = GENERATE_COPY(
      Case{"duplicated", journal + row, "journal.csv:10: episode"},
      Case{"altered", with_field(5, "270"), "journal.csv:2: column push.direction_deg: 270 is not the campaign's"},
      Case{"nan", with_field(13, "nan"), "journal.csv:2: column max_dcm_error: nan is not a finite value"});
  CAPTURE(c.name);
  const fs::path folder = scratch_dir() / ("corrupt-" + c.name);
  fs::remove_all(folder);
  fs::copy(done, folder);
  std::ofstream(folder / "journal.csv", std::ios::binary) << c.journal;
  const auto before = contents(folder);
  const auto r = run_cli(run_args((folder / "campaign.toml").string(), folder, "--resume"));
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains(c.message));
  CHECK_THAT(r.err, Contains("delete"));
  CHECK(contents(folder) == before);
}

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
