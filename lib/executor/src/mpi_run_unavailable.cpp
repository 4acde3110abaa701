/// @file
/// run_under_mpi in a build configured without MPI.

#include "dcmstress/executor/mpi_run.hpp"
#include "dcmstress/input_error.hpp"

namespace dcmstress::executor {

bool run_under_mpi(const MpiLaunch& launch, MpiRunSteps&, const PoolOptions&) {
  throw InputError(launch.describe() +
                   ": this dcmstress was built without MPI (CMake found none, or DCMSTRESS_WITH_MPI=OFF; install "
                   "libopenmpi-dev, then reconfigure and rebuild), so it cannot share a campaign between ranks; run it "
                   "without mpirun (-j threads), or split the campaign with --shard K/N");
}

}  // namespace dcmstress::executor
