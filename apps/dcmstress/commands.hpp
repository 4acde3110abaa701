#pragma once
/// @file
/// Each subcommand lives in its own cmd_<name>.cpp and registers itself on
/// the top-level CLI11 app through one of these functions.

#include <stdexcept>

#include <CLI/CLI.hpp>

namespace dcmstress::app {

/// A command stopped by Ctrl-C or SIGTERM with its work kept; main exits 130.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `plan`: the planned DCM/VRP reference of a footstep file as CSV.
void add_plan_command(CLI::App& app);
/// `step-adjust`: one push recovery solve as JSON.
void add_step_adjust_command(CLI::App& app);
/// `dcmstress episode`: one episode in Bullet (cmd_episode.cpp).
void add_episode_command(CLI::App& app);
/// `dcmstress robot info|check DIR` (cmd_robot.cpp).
void add_robot_command(CLI::App& app);
/// `dcmstress run CAMPAIGN --out DIR`: a Monte Carlo campaign (cmd_run.cpp).
void add_run_command(CLI::App& app);
/// `dcmstress merge DIR... --out DIR`: the shards of a campaign joined (cmd_merge.cpp).
void add_merge_command(CLI::App& app);

}  // namespace dcmstress::app
