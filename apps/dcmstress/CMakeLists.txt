add_executable(dcmstress
  main.cpp
  cmd_robot.cpp
)
target_compile_definitions(dcmstress PRIVATE DCMSTRESS_VERSION="${PROJECT_VERSION}")
target_link_libraries(dcmstress PRIVATE dcmstress::common CLI11::CLI11)
target_link_libraries(dcmstress PRIVATE dcmstress::campaign)
