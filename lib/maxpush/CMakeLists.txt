# lib/maxpush: `dcmstress max-push`, the largest recoverable push by
# bisection, or the recovery curve (J50 with its interval), per strategy,
# direction and push timing: its campaign files, the search rules, the
# searches on a pool of threads, their journals, result files and plots.
# May use lib/campaign (campaign files and episodes), lib/episode,
# lib/executor, lib/io and lib/stats.
add_library(dcmstress_maxpush STATIC
  src/curve_journal.cpp
  src/curve_nuisance.cpp
  src/curve_output.cpp
  src/curve_runner.cpp
  src/curve_search.cpp
  src/max_push_command.cpp
  src/max_push_journal.cpp
  src/max_push_output.cpp
  src/max_push_runner.cpp
  src/max_push_search.cpp
  src/max_push_spec.cpp
  src/max_push_toml.cpp
  src/trial_runner.cpp
)
add_library(dcmstress::maxpush ALIAS dcmstress_maxpush)
target_include_directories(dcmstress_maxpush PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcmstress_maxpush
  PUBLIC dcmstress::campaign dcmstress::episode dcmstress::executor dcmstress::io dcmstress::stats
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::URDFDOM)
