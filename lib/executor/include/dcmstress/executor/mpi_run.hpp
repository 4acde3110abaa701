#pragma once
/// @file
/// A run of numbered tasks as one rank of an MPI job (`mpirun -n N
/// dcmstress run ...`), with dynamic load balancing: rank 0 holds the
/// journal and hands out task indices one at a time to whichever rank asks
/// (a rank asks as one of its threads frees up, so tasks that end early,
/// like fallen episodes, leave no rank idle); the other ranks send each
/// finished task back as its journal row, which rank 0 hands to its sink at
/// once. Rank 0 also runs tasks on its own pool of threads while its main
/// thread coordinates, so -n N keeps N ranks x -j threads busy. What a task
/// is stays the caller's (MpiRunSteps).
///
/// MPI_Init is only called here, and only when the process was launched
/// under MPI; a build without MPI (mpi_run_unavailable.cpp) says so.

#include <cstddef>
#include <optional>
#include <string>

#include "dcmstress/executor/shard.hpp"
#include "dcmstress/executor/task_pool.hpp"

namespace dcmstress::executor {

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

/// The steps of a run around its tasks, which the MPI executor calls on the ranks named.
class MpiRunSteps {
 public:
  virtual ~MpiRunSteps() = default;
  /// Every rank: loads and checks the input.
  virtual void load() = 0;
  /// Every rank, after load(): the task of one pool thread, which runs a task
  /// and returns its journal row, line break included (called once on each
  /// thread, as RowTaskFactory; the task must not throw for what happens
  /// inside it).
  virtual RowTask thread_task() = 0;
  /// Rank 0, once every rank has loaded: prepares the output folder, writes
  /// the manifest (with the number of ranks) and returns what the run has to do.
  virtual PendingTasks open_output(std::size_t ranks) = 0;
  /// Rank 0, after open_output(): takes every finished row, from any rank.
  virtual RowSink& sink() = 0;
};

/// Runs the pending tasks over the ranks of the MPI job, each rank on a pool
/// as `pool` says (its stop flag ends the run as Ctrl-C does: no new task
/// starts anywhere). A failed load() or open_output() ends every rank before
/// any task runs: rank 0 throws its own error or one naming the rank that
/// failed, a failing rank > 0 throws its error unless rank 0 failed too (one
/// message, not N), the others return.
/// @returns true on rank 0 once every row is in its sink; false on the other ranks.
/// @throws dcmstress::InputError if this build has no MPI, or if MPI finds
///   another number of ranks than mpirun announced (a different MPI).
bool run_under_mpi(const MpiLaunch& launch, MpiRunSteps& steps, const PoolOptions& pool);

}  // namespace dcmstress::executor
