#pragma once
/// @file
/// Each subcommand lives in its own cmd_<name>.cpp and registers itself on
/// the top-level CLI11 app through one of these functions.

#include <CLI/CLI.hpp>

namespace dcmstress::app {

}  // namespace dcmstress::app
