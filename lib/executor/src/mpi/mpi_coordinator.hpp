#pragma once
/// @file
/// The coordinator rank (rank 0) of an MPI run (mpi_protocol.hpp).

#include <cstddef>
#include <vector>

#include "dcmstress/executor/task_pool.hpp"

namespace dcmstress::executor {

/// Runs the tasks `todo` on a local pool (`pool`) and on the other `ranks -
/// 1` ranks, handing out the next index to whoever asks first, and gives
/// every finished row to `sink` as it arrives. The main thread serves the
/// workers; it waits for their messages by probing once a millisecond and
/// sleeping in between, as OpenMPI's blocking receive would spin a core.
/// Once `pool.stop` is raised no rank gets new work. Returns when the local
/// pool and every worker are done.
/// @throws the first failure of the sink (a disk error; no new task starts
///   after it, the running ones are still handed on if possible).
void coordinate(std::size_t ranks, std::vector<std::size_t> todo, const RowTaskFactory& task, RowSink& sink,
                const PoolOptions& pool);

}  // namespace dcmstress::executor
