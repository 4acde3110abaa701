# lib/control: the walking controller. May use lib/dcm and lib/model; knows nothing of Bullet or files.
add_library(dcmstress_control
  src/contact_schedule.cpp
  src/gait.cpp
  src/reference_pipeline.cpp
  src/strategy.cpp
  src/swing_trajectory.cpp
  src/walking_controller.cpp
  src/whole_body_controller.cpp
  src/wrench_distribution.cpp
)
add_library(dcmstress::control ALIAS dcmstress_control)
target_include_directories(dcmstress_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcmstress_control PUBLIC dcmstress::dcm dcmstress::model Eigen3::Eigen)
if(EXISTS ${PROJECT_SOURCE_DIR}/scratch/bringup.cpp)
  add_executable(bringup ${PROJECT_SOURCE_DIR}/scratch/bringup.cpp)
  target_link_libraries(bringup PRIVATE dcmstress::control dcmstress::sim)

  add_executable(explore ${PROJECT_SOURCE_DIR}/scratch/explore.cpp)
  target_link_libraries(explore PRIVATE dcmstress::campaign)
endif()
