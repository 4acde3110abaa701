#pragma once
/// @file
/// Each subcommand lives in its own cmd_<name>.cpp and registers itself on
/// the top-level CLI11 app through one of these functions.

#include <CLI/CLI.hpp>

namespace dcmstress::app {

/// `dcmstress robot info|check DIR` (cmd_robot.cpp).
void add_robot_command(CLI::App& app);

}  // namespace dcmstress::app
