# lib/campaign: see the layer table in README.md.
add_library(dcmstress_campaign
  src/robot_config.cpp
  src/robot_model.cpp
  src/strict_toml_table.cpp
)
target_include_directories(dcmstress_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcmstress_campaign
  PUBLIC dcmstress::common dcmstress::model Eigen3::Eigen
  PRIVATE tomlplusplus::tomlplusplus)
add_library(dcmstress::campaign ALIAS dcmstress_campaign)
