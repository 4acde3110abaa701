# lib/campaign: parsing of user files (CSV, TOML), robot folders, episodes,
# campaigns, results. May use every library below apps.
add_library(dcmstress_campaign STATIC
  src/baseline_check.cpp
  src/build_info.cpp
  src/campaign_output.cpp
  src/campaign_plan.cpp
  src/campaign_runner.cpp
  src/campaign_toml.cpp
  src/counter_random.cpp
  src/episode.cpp
  src/episode_output.cpp
  src/episode_pool.cpp
  src/episode_record.cpp
  src/episode_toml.cpp
  src/footstep_csv.cpp
  src/journal.cpp
  src/manifest_json.cpp
  src/max_push_journal.cpp
  src/max_push_output.cpp
  src/max_push_runner.cpp
  src/max_push_search.cpp
  src/max_push_spec.cpp
  src/max_push_toml.cpp
  src/recovery_table.cpp
  src/robot_assets.cpp
  src/robot_config.cpp
  src/robot_model.cpp
  src/strict_toml_table.cpp
  src/svg_heatmap.cpp
  src/svg_plot.cpp
  src/svg_polar.cpp
)
target_include_directories(dcmstress_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcmstress_campaign
  PUBLIC dcmstress::common dcmstress::dcm dcmstress::model dcmstress::control dcmstress::sim Eigen3::Eigen
  PRIVATE tomlplusplus::tomlplusplus PkgConfig::URDFDOM nlohmann_json::nlohmann_json)
add_library(dcmstress::campaign ALIAS dcmstress_campaign)

# Build facts for manifest.json (build_info.hpp); the commit is read at configure time.
find_package(Git QUIET)
set(DCMSTRESS_GIT_COMMIT "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE DCMSTRESS_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                  RESULT_VARIABLE git_status)
  if(NOT git_status EQUAL 0)
    set(DCMSTRESS_GIT_COMMIT "unknown")
  endif()
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
set_source_files_properties(src/build_info.cpp PROPERTIES COMPILE_DEFINITIONS
  "DCMSTRESS_BUILD_VERSION=\"${PROJECT_VERSION}\";DCMSTRESS_BUILD_GIT_COMMIT=\"${DCMSTRESS_GIT_COMMIT}\";DCMSTRESS_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";DCMSTRESS_BUILD_CXX_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}\";DCMSTRESS_BUILD_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\";DCMSTRESS_BUILD_BULLET_VERSION=\"${BULLET_VERSION}\"")
