#pragma once
/// @file
/// Test helpers of the `dcmstress run` CLI tests (test_cli_run.cpp,
/// test_cli_mpi.cpp): two small real campaigns (3-step walks), and running,
/// interrupting and comparing their output folders.

#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <string>

#include "dcmstress/test/cli_runner.hpp"
#include "dcmstress/test/same_files.hpp"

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

/// Runs the campaign file into out; requires success.
inline void run_ok(const std::string& file, const std::filesystem::path& out, const std::string& flags) {
  const auto r = run_cli("run " + shell_quote(file) + " --out " + shell_quote(out) + " -q " + flags);
  INFO(r.err);
  REQUIRE(r.status == 0);
}

inline void require_same_results(const std::filesystem::path& a, const std::filesystem::path& b) {
  require_same_files(a, b,
                     {"episodes.csv", "recovery.csv", "summary.json", "report.md", "recovery_ankle.svg",
                      "difference_ankle+stepping_minus_ankle.svg"});
}

/// Starts `command` (a shell command line running a campaign into out),
/// waits until out's journal holds `rows` episodes (or the command ended),
/// then sends it `signal`; the command's exit status.
inline int interrupt_run(const std::string& command, const std::filesystem::path& out, std::size_t rows, int signal) {
  return run_shell_interrupted(command, has_lines(out / "journal.csv", rows + 1), signal).status;
}

}  // namespace dcmstress::test
