#pragma once
/// @file
/// `dcmstress run`: a campaign run into its output folder from start to end,
/// on a pool of threads or on the ranks of an MPI job (executor/mpi_run.hpp),
/// or one shard of it: load and check the campaign and its robot, prepare
/// the folder, journal the episodes as they finish with progress on stderr,
/// stop cleanly on Ctrl-C, SIGTERM or SIGUSR2, then the manifest, the
/// results and the printed table.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "dcmstress/executor/mpi_run.hpp"
#include "dcmstress/executor/output_folder.hpp"
#include "dcmstress/executor/shard.hpp"

namespace dcmstress::campaign {

struct RunRequest {
  std::filesystem::path campaign_file;
  std::filesystem::path out;
  unsigned threads = 1;  ///< per rank
  executor::Shard shard;
  executor::ExistingResults existing = executor::ExistingResults::Refuse;
  std::optional<std::string> engine;          ///< --engine: replaces the campaign file's engine
  std::optional<std::string> controller;      ///< --controller: replaces the campaign file's controller
  executor::MpiLaunch mpi;                    ///< run as a rank of an MPI job when active()
  bool quiet = false;                         ///< no progress on stderr
  std::optional<std::size_t> inject_failure;  ///< test hook: this episode throws instead of running
  bool shared_prefix = true;                  ///< simulate what episodes share once (shared_prefix.hpp)
  std::string command_line;                   ///< for the manifest
};

/// Runs the request; on the rank holding the output (rank 0, or the only
/// process) prints the recovery tables and where the results are to `report`.
/// @throws dcmstress::InputError for a bad campaign, robot or folder (nothing
///   run), dcmstress::ExitStatus 130 when interrupted (the finished episodes
///   are in the journal; --resume continues).
void run_campaign_command(const RunRequest& request, std::ostream& report);

}  // namespace dcmstress::campaign
