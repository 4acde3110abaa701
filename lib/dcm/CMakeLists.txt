# lib/dcm: the paper's math. Eigen only, no I/O, no allocation per control tick.
add_library(dcmstress_dcm STATIC
  src/ankle_set.cpp
  src/convex_polygon.cpp
  src/dcm_integrator.cpp
  src/footstep_plan.cpp
  src/footstep_sensitivity.cpp
  src/phase.cpp
  src/reference_generator.cpp
  src/step_adjuster.cpp
  src/step_limits.cpp
  src/stumble.cpp
  src/timing.cpp
  src/tracking.cpp
)
target_include_directories(dcmstress_dcm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcmstress_dcm PUBLIC Eigen3::Eigen)
add_library(dcmstress::dcm ALIAS dcmstress_dcm)
