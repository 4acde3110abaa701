# Tests of apps; one executable per unit (dcmstress_test in cmake/dcmstress_helpers.cmake).
# They run the built CLI binary and check its output and exit status.
foreach(unit cli_plan cli_step_adjust)
  dcmstress_test(test_apps_${unit} SOURCES test_${unit}.cpp LIBS nlohmann_json::nlohmann_json LABELS unit)
  target_compile_definitions(test_apps_${unit} PRIVATE DCMSTRESS_EXE="$<TARGET_FILE:dcmstress>")
  add_dependencies(test_apps_${unit} dcmstress)
endforeach()
dcmstress_test(test_apps_cmd_robot SOURCES test_cmd_robot.cpp)
target_compile_definitions(test_apps_cmd_robot PRIVATE DCMSTRESS_EXE="$<TARGET_FILE:dcmstress>")
add_dependencies(test_apps_cmd_robot dcmstress)
dcmstress_test(test_apps_cli_episode SOURCES test_cli_episode.cpp LIBS nlohmann_json::nlohmann_json LABELS sim)
target_compile_definitions(test_apps_cli_episode PRIVATE DCMSTRESS_EXE="$<TARGET_FILE:dcmstress>")
add_dependencies(test_apps_cli_episode dcmstress)
