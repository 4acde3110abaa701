add_executable(dcmstress
  main.cpp
)
target_compile_definitions(dcmstress PRIVATE DCMSTRESS_VERSION="${PROJECT_VERSION}")
target_link_libraries(dcmstress PRIVATE dcmstress::common CLI11::CLI11)
