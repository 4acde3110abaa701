# lib/model: the controller's robot model (kinematics, Jacobians, CoM, gravity,
# mass matrix). May use: common, Eigen, urdfdom (URDF reading only).
add_library(dcmstress_model
  src/center_of_mass.cpp
  src/centroidal_momentum.cpp
  src/configuration.cpp
  src/data.cpp
  src/gravity.cpp
  src/inverse_dynamics.cpp
  src/kinematics.cpp
  src/mass_matrix.cpp
  src/model.cpp
  src/stance.cpp
  src/update.cpp
  src/urdf_loader.cpp
)
target_include_directories(dcmstress_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcmstress_model
  PUBLIC dcmstress::common Eigen3::Eigen
  PRIVATE PkgConfig::URDFDOM)
add_library(dcmstress::model ALIAS dcmstress_model)
