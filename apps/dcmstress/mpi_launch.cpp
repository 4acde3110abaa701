#include <charconv>
#include <cstdlib>
#include <string_view>

#include "dcmstress/input_error.hpp"
#include "mpi_run.hpp"

namespace dcmstress::app {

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
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), launch.mpirun_ranks);
  if (ec != std::errc() || end != text.data() + text.size() || launch.mpirun_ranks == 0)
    throw InputError("the environment variable OMPI_COMM_WORLD_SIZE is '" + std::string(text) +
                     "', not a number of ranks (set by mpirun)");
  return launch;
}

}  // namespace dcmstress::app
