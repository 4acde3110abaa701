#pragma once
/// @file
/// Test helpers of the `dcmstress run` CLI tests (test_cli_run.cpp,
/// test_cli_mpi.cpp): two small real campaigns (3-step walks), and running,
/// interrupting and comparing their output folders.

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "run_cli.hpp"

namespace dcmstress::test {

/// 8 episodes.
inline const std::string kCampaign =
    "strategies = [\"ankle\", \"ankle+stepping\"]\nseed = 11\n[gait]\nsteps = 3\n[push]\nstep = 1\n"
    "offset = { distribution = \"uniform\", min = 0.0, max = 0.2 }\ndirection_deg = [90, 180]\nimpulse = [10, 26]\n"
    "[termination]\nsettle_time = 0.3\n";

/// The same walk with 18 episodes, long enough to be stopped in the middle.
inline const std::string kLonger =
    "strategies = [\"ankle\", \"ankle+stepping\"]\nseed = 5\n[gait]\nsteps = 3\n[push]\nstep = 1\n"
    "offset = { distribution = \"uniform\", min = 0.0, max = 0.2 }\ndirection_deg = [90, 180, 270]\nimpulse = [10, 18, 26]\n"
    "[termination]\nsettle_time = 0.3\n";

inline const char* const kResultFiles[] = {"episodes.csv", "recovery.csv", "summary.json", "report.md",
                                           "recovery_ankle.svg", "difference_ankle+stepping_minus_ankle.svg"};

inline std::string read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The path single-quoted for the shell.
inline std::string q(const std::filesystem::path& p) {
  std::string quoted(1, '\'');
  quoted += p.string();
  quoted += '\'';
  return quoted;
}

/// Runs the campaign file into out; requires success.
inline void run_ok(const std::string& file, const std::filesystem::path& out, const std::string& flags) {
  const auto r = run_cli("run " + q(file) + " --out " + q(out) + " -q " + flags);
  INFO(r.err);
  REQUIRE(r.status == 0);
}

inline void require_same_results(const std::filesystem::path& a, const std::filesystem::path& b) {
  for (const char* name : kResultFiles) {
    INFO(name);
    REQUIRE(std::filesystem::exists(a / name));
    CHECK(read(a / name) == read(b / name));
  }
}

inline std::size_t lines(const std::filesystem::path& file) {
  const std::string text = read(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

/// Starts `command` (a shell command line running a campaign into out) in
/// the background, waits until out's journal holds `rows` episodes (or the
/// command ended), then sends it `signal`; the command's exit status.
inline int interrupt_run(const std::string& command, const std::filesystem::path& out, std::size_t rows,
                         const char* signal) {
  const std::filesystem::path journal = out / "journal.csv";
  const std::string script = write_file("interrupt.sh",
      command + " >/dev/null 2>&1 &\n"
      "pid=$!\n"
      "while kill -0 $pid 2>/dev/null && [ \"$(cat " + q(journal) + " 2>/dev/null | wc -l)\" -lt " + std::to_string(rows + 1) + " ]; do\n"
      "  sleep 0.02\n"
      "done\n"
      "kill -" + signal + " $pid\n"
      "{ wait $pid; } 2>/dev/null\n");
  const int raw = std::system(("bash " + q(script)).c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

}  // namespace dcmstress::test
