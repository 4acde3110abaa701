#pragma once
/// @file
/// Options shared by the commands that inspect the DCM math on a footstep
/// file (plan, step-adjust), and their checks at the CLI boundary.

#include <string>

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include "dcmstress/dcm/footstep_plan.hpp"
#include "dcmstress/dcm/timing.hpp"

namespace dcmstress::app {

struct GaitOptions {
  std::string footsteps;  ///< path of the footstep CSV
  double t_ss = 0.0;      ///< s
  double t_ds = 0.0;      ///< s
  double dz = 0.0;        ///< m
};

/// Adds --footsteps, --t-ss, --t-ds, --dz (all required) to a subcommand.
void add_gait_options(CLI::App& cmd, GaitOptions& options);

/// The timing, after checking each value is finite and > 0.
/// @throws InputError naming the option and the allowed range.
dcm::Timing checked_timing(const GaitOptions& options);

/// Throws InputError unless value is finite and > 0 (unit names the unit).
void require_positive(const char* option, double value, const char* unit);

/// Parses "A,B" into two finite numbers; throws InputError naming the option.
Eigen::Vector2d parse_pair(const char* option, const std::string& text);

}  // namespace dcmstress::app
