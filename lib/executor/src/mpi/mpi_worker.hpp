#pragma once
/// @file
/// A worker rank (rank > 0) of an MPI run (mpi_protocol.hpp).

#include "dcmstress/executor/task_pool.hpp"

namespace dcmstress::executor {

/// Runs tasks on a pool whose source and sink are the coordinator, until it
/// hands out no more work or `pool.stop` is raised, then tells it that this
/// rank is done (also when the pool failed).
/// @throws the pool's failure, after telling the coordinator.
void work_for_coordinator(const RowTaskFactory& task, const PoolOptions& pool);

}  // namespace dcmstress::executor
