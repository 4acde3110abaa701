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
  signal_watcher.cpp
)
target_compile_definitions(dcmstress PRIVATE DCMSTRESS_VERSION="${PROJECT_VERSION}")
target_link_libraries(dcmstress PRIVATE dcmstress::common dcmstress::campaign dcmstress::dcm CLI11::CLI11
  nlohmann_json::nlohmann_json)
find_package(Threads REQUIRED)
target_link_libraries(dcmstress PRIVATE Threads::Threads)
