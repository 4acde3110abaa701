# lib/control: the walking controller. May use lib/dcm, lib/model and lib/qp; knows nothing of Bullet or files.
add_library(dcmstress_control
  src/contact_schedule.cpp
  src/gait.cpp
  src/qp_whole_body_controller.cpp
  src/reference_pipeline.cpp
  src/strategy.cpp
  src/swing_trajectory.cpp
  src/walking_controller.cpp
  src/task_accelerations.cpp
  src/whole_body_controller.cpp
  src/whole_body_kind.cpp
  src/wrench_distribution.cpp
)
add_library(dcmstress::control ALIAS dcmstress_control)
target_include_directories(dcmstress_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcmstress_control PUBLIC dcmstress::dcm dcmstress::model dcmstress::qp Eigen3::Eigen)
