# Tests of apps; one executable per unit (dcmstress_test in cmake/dcmstress_helpers.cmake).
dcmstress_test(test_apps_cmd_robot SOURCES test_cmd_robot.cpp)
target_compile_definitions(test_apps_cmd_robot PRIVATE DCMSTRESS_EXE="$<TARGET_FILE:dcmstress>")
add_dependencies(test_apps_cmd_robot dcmstress)
