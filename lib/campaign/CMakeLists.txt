# lib/campaign: parsing of user files (CSV, TOML), episodes, campaigns, results.
# Other units append their sources with target_sources(dcmstress_campaign PRIVATE ...).
add_library(dcmstress_campaign STATIC
  src/footstep_csv.cpp
)
target_include_directories(dcmstress_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcmstress_campaign PUBLIC dcmstress::common dcmstress::dcm)
add_library(dcmstress::campaign ALIAS dcmstress_campaign)
