# dcmstress_test(NAME SOURCES... LIBS ... LABELS ...)
# One Catch2 executable per unit, registered with ctest under the given labels
# (unit: seconds in all; sim: Bullet episodes; campaign: whole campaigns).
function(dcmstress_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE dcmstress_catch_main ${ARG_LIBS})
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# dcmstress_cli_test(NAME SOURCES...): a test that runs the built dcmstress
# binary on small real campaigns (label campaign: seconds to a minute each).
function(dcmstress_cli_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  dcmstress_test(${name} SOURCES ${ARG_SOURCES} LIBS dcmstress::test_cli LABELS campaign)
endfunction()

# dcmstress_bench(NAME SOURCES... LIBS ...): a Google Benchmark binary.
function(dcmstress_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE benchmark::benchmark_main ${ARG_LIBS})
endfunction()
