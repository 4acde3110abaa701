add_library(dcmstress_catch_main STATIC catch_main.cpp)
target_link_libraries(dcmstress_catch_main PUBLIC Catch2::Catch2)

# Shared test helpers (tests/support/CMakeLists.txt), before the tests that link them.
add_subdirectory(support)

add_subdirectory(io)
add_subdirectory(stats)
add_subdirectory(dcm)
add_subdirectory(qp)
add_subdirectory(model)
add_subdirectory(mesh)
add_subdirectory(sim)
add_subdirectory(control)
add_subdirectory(robot)
add_subdirectory(episode)
add_subdirectory(executor)
add_subdirectory(campaign)
add_subdirectory(maxpush)
add_subdirectory(check)
add_subdirectory(apps)

# The tree is formatted per .clang-format (scripts/format.sh fixes it).
add_test(NAME check_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-format.sh WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(check_format PROPERTIES LABELS unit)
