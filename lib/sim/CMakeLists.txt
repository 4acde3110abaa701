# lib/sim: the robot in a whole-body physics engine, Bullet's Featherstone
# engine or MuJoCo. May use lib/common, lib/mesh (its geometry; lib/sim reads
# no files), Eigen and urdfdom; Bullet and MuJoCo stay private: the public
# headers expose Eigen types only.
# MuJoCo 2.2 from Debian's libmujoco-dev (scripts/install-deps.sh). Its CMake
# package lists /usr/include/libqhull_r/, which the package does not install,
# so the header and the library are found directly (docs/mujoco.md).
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)

add_library(dcmstress_sim
  src/body_error.cpp
  src/bullet_backend.cpp
  src/bullet_contacts.cpp
  src/bullet_ground.cpp
  src/bullet_world.cpp
  src/engine_kind.cpp
  src/contact_sensing.cpp
  src/fall.cpp
  src/fall_detection.cpp
  src/lip_world.cpp
  src/mesh_collider.cpp
  src/mujoco_backend.cpp
  src/mujoco_model.cpp
  src/mujoco_world.cpp
  src/perturbation.cpp
  src/robot_description.cpp
  src/simulation_check.cpp
  src/simulator.cpp
  src/state_mapping.cpp
  src/support_polygon.cpp
  src/world.cpp)
add_library(dcmstress::sim ALIAS dcmstress_sim)
target_include_directories(dcmstress_sim
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# PkgConfig::BULLET is an imported target: its headers are SYSTEM (no warnings
# of theirs) and it brings -DBT_USE_DOUBLE_PRECISION.
target_link_libraries(dcmstress_sim
  PUBLIC dcmstress::common Eigen3::Eigen PkgConfig::URDFDOM
  PRIVATE dcmstress::mesh PkgConfig::BULLET ${MUJOCO_LIBRARY})
target_include_directories(dcmstress_sim SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
