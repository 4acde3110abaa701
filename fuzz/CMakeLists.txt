# fuzz: one libFuzzer target per parser, built only with -DDCMSTRESS_FUZZ=ON
# and clang (docs/reliability.md, "Fuzzing"). Each target is also a ctest
# test of label `fuzz`: a run of DCMSTRESS_FUZZ_SECONDS (default 60) from the
# committed seeds in fuzz/corpus/<target>, new inputs kept in the build folder.
set(DCMSTRESS_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz test runs")
set(fuzz_targets campaign_toml episode_toml max_push_toml robot_toml footstep_csv journal baseline_csv urdf)
set(fuzz_libs_campaign_toml dcmstress::campaign)
set(fuzz_libs_episode_toml dcmstress::episode)
set(fuzz_libs_max_push_toml dcmstress::maxpush)
set(fuzz_libs_robot_toml dcmstress::robot dcmstress::io)
set(fuzz_libs_footstep_csv dcmstress::episode)
set(fuzz_libs_journal dcmstress::campaign)
set(fuzz_libs_baseline_csv dcmstress::check)
set(fuzz_libs_urdf dcmstress::model dcmstress::io)
foreach(target ${fuzz_targets})
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ${fuzz_libs_${target}})
  target_compile_definitions(fuzz_${target} PRIVATE DCMSTRESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set(found ${CMAKE_CURRENT_BINARY_DIR}/found/${target})
  file(MAKE_DIRECTORY ${found})
  add_test(NAME fuzz_${target}
           COMMAND fuzz_${target} -max_total_time=${DCMSTRESS_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -print_final_stats=1 ${found} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set_tests_properties(fuzz_${target} PROPERTIES LABELS fuzz TIMEOUT 0
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endforeach()
