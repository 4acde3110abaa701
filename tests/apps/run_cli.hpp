#pragma once
/// @file
/// Forwarding header, kept only because tests/campaign (cli_run_helpers.hpp,
/// test_cli_max_push.cpp) includes "run_cli.hpp" through tests/apps: the CLI
/// runner is tests/support's dcmstress/test/cli_runner.hpp. Delete this file
/// once tests/campaign includes that one.

#include "../support/include/dcmstress/test/cli_runner.hpp"
