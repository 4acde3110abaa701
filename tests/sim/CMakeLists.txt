# Tests of sim; one executable per unit (dcmstress_test in cmake/dcmstress_helpers.cmake).
# Tests of internal units include lib/sim/src (private headers, none of them Bullet's).
set(SIM_PRIVATE ${PROJECT_SOURCE_DIR}/lib/sim/src)

dcmstress_test(test_sim_support_polygon SOURCES test_support_polygon.cpp LIBS dcmstress::sim LABELS unit)
target_include_directories(test_sim_support_polygon PRIVATE ${SIM_PRIVATE})
dcmstress_test(test_sim_fall_detection SOURCES test_fall_detection.cpp LIBS dcmstress::sim LABELS unit)
target_include_directories(test_sim_fall_detection PRIVATE ${SIM_PRIVATE})
dcmstress_test(test_sim_robot_description SOURCES test_robot_description.cpp LIBS dcmstress::sim LABELS unit)
target_include_directories(test_sim_robot_description PRIVATE ${SIM_PRIVATE})
dcmstress_test(test_sim_engine_kind SOURCES test_engine_kind.cpp LIBS dcmstress::sim LABELS unit)
find_package(Threads REQUIRED)
dcmstress_test(test_sim_simulator SOURCES test_simulator.cpp LIBS dcmstress::sim Threads::Threads LABELS unit)

# TORO against lib/model (tests only: lib/sim itself does not use lib/model);
# TORO from robots/toro through tests/support.
dcmstress_test(test_sim_toro_vs_model SOURCES test_toro_vs_model.cpp
  LIBS dcmstress::sim dcmstress::model dcmstress::test_toro LABELS sim)
dcmstress_test(test_sim_toro_episodes SOURCES test_toro_episodes.cpp
  LIBS dcmstress::sim dcmstress::model dcmstress::test_toro LABELS sim)
dcmstress_test(test_sim_lip_world SOURCES test_lip_world.cpp LIBS dcmstress::sim LABELS unit)

# Whole episodes on MuJoCo (lib/episode's runner): the gait envelope, one
# ctest test per gait (label gaits), and a push (label sim).
add_executable(test_sim_mujoco_episodes test_mujoco_episodes.cpp)
target_link_libraries(test_sim_mujoco_episodes PRIVATE dcmstress_catch_main dcmstress::episode dcmstress::test_toro)
target_include_directories(test_sim_mujoco_episodes PRIVATE ${PROJECT_SOURCE_DIR}/tests/episode)
foreach(gait long longer backward fast lateral turning)
  add_test(NAME test_sim_mujoco_gait_${gait} COMMAND test_sim_mujoco_episodes "[${gait}]"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(test_sim_mujoco_gait_${gait} PROPERTIES LABELS gaits)
endforeach()
add_test(NAME test_sim_mujoco_push COMMAND test_sim_mujoco_episodes "[push]" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_sim_mujoco_push PROPERTIES LABELS sim)

# Today's MJCF text and trajectories, stored: a default world reproduces them bit for bit.
dcmstress_test(test_sim_world_default SOURCES test_world_default.cpp LIBS dcmstress::sim LABELS unit)
target_include_directories(test_sim_world_default PRIVATE ${SIM_PRIVATE})
# The static world (boxes, a raised ground, height fields, obstacles) on a one-sole block.
dcmstress_test(test_sim_world SOURCES test_world.cpp LIBS dcmstress::sim LABELS unit)
dcmstress_test(test_sim_world_validation SOURCES test_world_validation.cpp LIBS dcmstress::sim LABELS unit)
dcmstress_test(test_sim_toro_world SOURCES test_toro_world.cpp
  LIBS dcmstress::sim dcmstress::model dcmstress::test_toro LABELS sim)
dcmstress_test(test_sim_body_error SOURCES test_body_error.cpp LIBS dcmstress::sim LABELS unit)
target_include_directories(test_sim_body_error PRIVATE ${SIM_PRIVATE})
# TORO with mesh feet written by the test against its box feet (lib/robot reads the meshes).
dcmstress_test(test_sim_mesh_feet SOURCES test_mesh_feet.cpp
  LIBS dcmstress::sim dcmstress::model dcmstress::test_toro LABELS sim)
dcmstress_test(test_sim_mesh_collider SOURCES test_mesh_collider.cpp LIBS dcmstress::sim LABELS unit)
target_include_directories(test_sim_mesh_collider PRIVATE ${SIM_PRIVATE})
