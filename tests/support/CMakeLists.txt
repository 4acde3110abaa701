# tests/support: the one copy of each test helper, for tests/ and bench/.
# Four targets, so that a test links only what it uses:
#   dcmstress::test_support             finite differences and random states on lib/model
#   dcmstress::test_toro                TORO from robots/toro (the only test code reading robot.toml)
#   dcmstress::test_cli                 the CLI runner (header-only; DCMSTRESS_EXE, builds dcmstress first)
#   dcmstress::test_allocation_counter  replaces operator new/delete and malloc: allocation tests only
# None needs Catch2 (bench/ links them too).
set(SUPPORT_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_library(dcmstress_test_support STATIC src/finite_difference.cpp src/random_state.cpp)
target_include_directories(dcmstress_test_support PUBLIC ${SUPPORT_INCLUDE})
target_link_libraries(dcmstress_test_support PUBLIC dcmstress::model Eigen3::Eigen)
add_library(dcmstress::test_support ALIAS dcmstress_test_support)

# lib/robot (robot.toml, the model with its sole frames, the stance); no physics engine.
add_library(dcmstress_test_toro STATIC src/toro.cpp)
target_include_directories(dcmstress_test_toro PUBLIC ${SUPPORT_INCLUDE})
target_link_libraries(dcmstress_test_toro PUBLIC dcmstress::robot dcmstress::model Eigen3::Eigen)
add_library(dcmstress::test_toro ALIAS dcmstress_test_toro)

add_library(dcmstress_test_cli INTERFACE)
target_include_directories(dcmstress_test_cli INTERFACE ${SUPPORT_INCLUDE})
target_compile_definitions(dcmstress_test_cli INTERFACE DCMSTRESS_EXE="$<TARGET_FILE:dcmstress>")
add_dependencies(dcmstress_test_cli dcmstress)
add_library(dcmstress::test_cli ALIAS dcmstress_test_cli)

# An OBJECT library: its one translation unit is linked into every executable
# that links it, directly (object files do not propagate to dependents), and
# into no other.
add_library(dcmstress_test_allocation_counter OBJECT src/allocation_counter.cpp)
target_include_directories(dcmstress_test_allocation_counter PUBLIC ${SUPPORT_INCLUDE})
add_library(dcmstress::test_allocation_counter ALIAS dcmstress_test_allocation_counter)

# The runner's and the finite differences' own checks (with the tests only).
if(TARGET dcmstress_catch_main)
  dcmstress_test(test_support SOURCES test_support.cpp LIBS dcmstress::test_support dcmstress::test_cli LABELS unit)
endif()
