# apps/dcmstress: the CLI. Each cmd_<name>.cpp maps the flags of one
# subcommand onto the library that does the work; nothing else lives here.
add_executable(dcmstress
  main.cpp
  commands.cpp
  gait_options.cpp
  cmd_check.cpp
  cmd_episode.cpp
  cmd_max_push.cpp
  cmd_merge.cpp
  cmd_plan.cpp
  cmd_robot.cpp
  cmd_run.cpp
  cmd_step_adjust.cpp
)
target_compile_definitions(dcmstress PRIVATE DCMSTRESS_VERSION="${PROJECT_VERSION}")
target_link_libraries(dcmstress PRIVATE
  dcmstress::common dcmstress::dcm dcmstress::robot dcmstress::episode dcmstress::executor
  dcmstress::campaign dcmstress::maxpush dcmstress::check CLI11::CLI11)
