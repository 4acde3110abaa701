#include <cstdlib>
#include <string_view>

#include "dcmstress/executor/mpi_run.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/io/csv_fields.hpp"

namespace dcmstress::executor {

std::string MpiLaunch::describe() const {
  if (flag) return "--mpi";
  const std::string n = std::to_string(mpirun_ranks);
  return "mpirun -n " + n + " (OMPI_COMM_WORLD_SIZE=" + n + ")";
}

MpiLaunch detect_mpi_launch(bool flag) {
  MpiLaunch launch;
  launch.flag = flag;
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (!size) return launch;
  const std::string_view text(size);
  const auto ranks = io::parse_number<std::size_t>(text);
  launch.mpirun_ranks = ranks.value_or(0);
  if (launch.mpirun_ranks == 0)
    throw InputError("the environment variable OMPI_COMM_WORLD_SIZE is '" + std::string(text) +
                     "', not a number of ranks (set by mpirun)");
  return launch;
}

}  // namespace dcmstress::executor
