#pragma once
/// @file
/// `dcmstress run` as one rank of an MPI job (`mpirun -n N dcmstress run
/// ...`), with dynamic load balancing: rank 0 holds the journal and hands
/// out episode indices one at a time to whichever rank asks (a rank asks as
/// one of its threads frees up, so fallen episodes, which end early, leave
/// no rank idle); the other ranks send each finished episode back as its
/// journal row, which rank 0 appends and flushes at once. Rank 0 also runs
/// episodes on its own pool of threads while its main thread coordinates,
/// so -n N keeps N ranks x -j threads busy.
///
/// MPI_Init is only called here, and only when the process was launched
/// under MPI; a build without MPI (mpi_run_unavailable.cpp) says so.

#include <cstddef>
#include <optional>
#include <string>

#include "dcmstress/campaign/campaign_runner.hpp"
#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/campaign/episode_pool.hpp"
#include "dcmstress/campaign/journal.hpp"
#include "dcmstress/campaign/robot_assets.hpp"

namespace dcmstress::app {

/// How this process was started: with --mpi, or by OpenMPI's mpirun, which
/// sets OMPI_COMM_WORLD_SIZE.
struct MpiLaunch {
  bool flag = false;             ///< --mpi was given
  std::size_t mpirun_ranks = 1;  ///< OMPI_COMM_WORLD_SIZE, 1 if unset
  /// Run under MPI: --mpi, or mpirun started more than one rank.
  bool active() const { return flag || mpirun_ranks > 1; }
  /// "--mpi" or "mpirun -n 4 (OMPI_COMM_WORLD_SIZE=4)", for messages.
  std::string describe() const;
};

/// The launch of this process, from --mpi and the environment.
/// @throws dcmstress::InputError if OMPI_COMM_WORLD_SIZE is not a positive number.
MpiLaunch detect_mpi_launch(bool flag);

/// The steps of `dcmstress run` around its episodes, which the MPI executor
/// calls on the ranks named.
class MpiRunSteps {
 public:
  virtual ~MpiRunSteps() = default;
  /// Every rank: loads and checks the campaign and its robot.
  virtual void load() = 0;
  /// After load().
  virtual const campaign::CampaignSpec& spec() const = 0;
  virtual const campaign::RobotAssets& robot() const = 0;
  /// Rank 0, once every rank has loaded: prepares the output folder, writes
  /// the manifest (with the number of ranks) and returns the journal.
  virtual campaign::Journal& open_output(std::size_t ranks) = 0;
  /// Rank 0, after open_output(): told of every finished episode.
  virtual campaign::RunObserver& observer() = 0;
};

/// Runs the shard's episodes that the journal lacks over the ranks of the
/// MPI job, each rank on a pool as `pool` says (its stop flag ends the run
/// as Ctrl-C does: no new episode starts anywhere). A failed load() or
/// open_output() ends every rank before any episode runs: rank 0 throws its
/// own error or one naming the rank that failed, a failing rank > 0 throws
/// its error unless rank 0 failed too (one message, not N), the others
/// return nothing.
/// @returns rank 0's report of the run; nothing on the other ranks.
/// @throws dcmstress::InputError if this build has no MPI, or if MPI finds
///   another number of ranks than mpirun announced (a different MPI).
std::optional<campaign::RunReport> run_campaign_under_mpi(const MpiLaunch& launch, MpiRunSteps& steps,
                                                          const campaign::Shard& shard,
                                                          const campaign::PoolOptions& pool);

}  // namespace dcmstress::app
