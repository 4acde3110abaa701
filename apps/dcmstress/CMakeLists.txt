add_executable(dcmstress
  main.cpp
  gait_options.cpp
  cmd_episode.cpp
  cmd_plan.cpp
  cmd_robot.cpp
  cmd_step_adjust.cpp
  cmd_run.cpp
  cmd_merge.cpp
  cmd_check.cpp
  cmd_max_push.cpp
  campaign_progress.cpp
  max_push_progress.cpp
  mpi_launch.cpp
  signal_watcher.cpp
)
target_compile_definitions(dcmstress PRIVATE DCMSTRESS_VERSION="${PROJECT_VERSION}")
target_link_libraries(dcmstress PRIVATE dcmstress::common dcmstress::campaign dcmstress::dcm CLI11::CLI11
  nlohmann_json::nlohmann_json)
find_package(Threads REQUIRED)
target_link_libraries(dcmstress PRIVATE Threads::Threads)

# The MPI executor of `run` (mpi_run.hpp): the only code that sees MPI, linked
# into the app alone; without MPI, mpi_run_unavailable.cpp tells the user this build has none.
if(MPI_CXX_FOUND)
  add_library(dcmstress_mpi STATIC mpi_run.cpp mpi_coordinator.cpp mpi_worker.cpp)
  target_link_libraries(dcmstress_mpi PRIVATE MPI::MPI_CXX)
else()
  add_library(dcmstress_mpi STATIC mpi_run_unavailable.cpp)
endif()
target_link_libraries(dcmstress_mpi PUBLIC dcmstress::common dcmstress::campaign CLI11::CLI11)
target_link_libraries(dcmstress PRIVATE dcmstress_mpi)
