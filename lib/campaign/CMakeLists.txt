# lib/campaign: parsing of user files (CSV, TOML), robot folders, episodes,
# campaigns, results. May use every library below apps.
add_library(dcmstress_campaign STATIC
  src/episode.cpp
  src/episode_output.cpp
  src/episode_toml.cpp
  src/footstep_csv.cpp
  src/robot_assets.cpp
  src/robot_config.cpp
  src/robot_model.cpp
  src/strict_toml_table.cpp
  src/svg_plot.cpp
)
target_include_directories(dcmstress_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcmstress_campaign
  PUBLIC dcmstress::common dcmstress::dcm dcmstress::model dcmstress::control dcmstress::sim Eigen3::Eigen
  PRIVATE tomlplusplus::tomlplusplus PkgConfig::URDFDOM nlohmann_json::nlohmann_json)
add_library(dcmstress::campaign ALIAS dcmstress_campaign)
