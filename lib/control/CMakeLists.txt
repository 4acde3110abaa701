# lib/control: the walking controller. May use lib/dcm and lib/model; knows nothing of Bullet or files.
add_library(dcmstress_control
  src/gait.cpp
  src/swing_trajectory.cpp
  src/wrench_distribution.cpp
)
add_library(dcmstress::control ALIAS dcmstress_control)
target_include_directories(dcmstress_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcmstress_control PUBLIC dcmstress::dcm Eigen3::Eigen)
