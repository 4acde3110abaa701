# lib/qp: dense strictly convex quadratic programs (Goldfarb-Idnani dual
# active set), for the QP whole-body controller. Debian 12 packages no small
# QP solver. May use Eigen and nothing of the project.
add_library(dcmstress_qp STATIC
  src/problem.cpp
  src/solver.cpp
)
add_library(dcmstress::qp ALIAS dcmstress_qp)
target_include_directories(dcmstress_qp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcmstress_qp PUBLIC Eigen3::Eigen)
