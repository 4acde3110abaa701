# lib/control: the walking controller. May use lib/dcm and lib/model; knows nothing of Bullet or files.
add_library(dcmstress_control
  src/swing_trajectory.cpp
)
add_library(dcmstress::control ALIAS dcmstress_control)
target_include_directories(dcmstress_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcmstress_control PUBLIC Eigen3::Eigen)
