#pragma once
/// @file
/// `dcmstress max-push`: the searches of a max-push campaign file run into
/// their output folder from start to end: load and check the campaign and
/// its robot, prepare the folder, journal every episode, progress on stderr,
/// stop cleanly on Ctrl-C or SIGTERM, then the manifest, the results and the
/// printed tables.

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "dcmstress/executor/output_folder.hpp"

namespace dcmstress::maxpush {

struct MaxPushRequest {
  std::filesystem::path campaign_file;
  std::filesystem::path out;
  unsigned threads = 1;
  executor::ExistingResults existing = executor::ExistingResults::Refuse;
  std::optional<std::string> engine;      ///< --engine: replaces the campaign file's engine
  std::optional<std::string> controller;  ///< --controller: replaces the campaign file's controller
  bool quiet = false;                     ///< no progress on stderr
  bool shared_prefix = true;              ///< branch trials from shared prefixes (trial_runner.hpp)
  std::string command_line;               ///< for the manifest
};

/// Runs the request and prints the tables and where the results are to `report`.
/// @throws dcmstress::InputError for a bad campaign, robot or folder (nothing
///   run), dcmstress::ExitStatus 130 when interrupted (every finished episode
///   is in the journal; --resume continues).
void max_push_command(const MaxPushRequest& request, std::ostream& report);

}  // namespace dcmstress::maxpush
