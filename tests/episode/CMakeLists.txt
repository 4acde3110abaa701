# Tests of lib/episode.
dcmstress_test(test_episode_footstep_csv SOURCES test_footstep_csv.cpp LIBS dcmstress::episode)
foreach(unit walking push stumble concurrency run world terrain sensing)
  dcmstress_test(test_episode_${unit} SOURCES test_episode_${unit}.cpp LIBS dcmstress::episode dcmstress::test_toro LABELS sim)
endforeach()
# The QP controller under model error, unseen ground and sensing (label robust).
dcmstress_test(test_episode_robust SOURCES test_episode_robust.cpp LIBS dcmstress::episode dcmstress::test_toro LABELS robust)
# Units that run no episode (label unit).
foreach(unit episode_result episode_toml episode_tables episode_recorder)
  dcmstress_test(test_episode_${unit} SOURCES test_${unit}.cpp LIBS dcmstress::episode LABELS unit)
endforeach()
dcmstress_test(test_episode_episode_output SOURCES test_episode_output.cpp
  LIBS dcmstress::episode dcmstress::test_cli LABELS unit)
# TORO's assets for the footstep plan (no simulation).
dcmstress_test(test_episode_episode_timeline SOURCES test_episode_timeline.cpp
  LIBS dcmstress::episode dcmstress::test_toro LABELS unit)
# The gait envelope (label gaits): one executable, one ctest test per gait,
# so that ctest -j runs them side by side.
add_executable(test_episode_gait_envelope test_episode_gait_envelope.cpp)
target_link_libraries(test_episode_gait_envelope PRIVATE dcmstress_catch_main dcmstress::episode dcmstress::test_toro)
foreach(gait long longer backward fast lateral turning)
  add_test(NAME test_episode_gait_${gait} COMMAND test_episode_gait_envelope "[${gait}]"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(test_episode_gait_${gait} PROPERTIES LABELS gaits)
endforeach()
# The reduced model (lip): its runner is private to lib/episode.
dcmstress_test(test_episode_reduced_episode SOURCES test_reduced_episode.cpp
  LIBS dcmstress::episode dcmstress::test_toro LABELS unit)
target_include_directories(test_episode_reduced_episode PRIVATE ${PROJECT_SOURCE_DIR}/lib/episode/src)
# The meters of both episode runners: private to lib/episode.
dcmstress_test(test_episode_episode_meter SOURCES test_episode_meter.cpp LIBS dcmstress::episode LABELS unit)
target_include_directories(test_episode_episode_meter PRIVATE ${PROJECT_SOURCE_DIR}/lib/episode/src)
dcmstress_test(test_episode_body_meter SOURCES test_body_meter.cpp
  LIBS dcmstress::episode dcmstress::test_toro dcmstress::test_allocation_counter LABELS unit)
target_include_directories(test_episode_body_meter PRIVATE ${PROJECT_SOURCE_DIR}/lib/episode/src)
# The world of an episode from its plan (no simulation): private to lib/episode.
dcmstress_test(test_episode_world_builder SOURCES test_world_builder.cpp
  LIBS dcmstress::episode dcmstress::test_toro LABELS unit)
target_include_directories(test_episode_world_builder PRIVATE ${PROJECT_SOURCE_DIR}/lib/episode/src)
# What the controller measures ([sensing]): private to lib/episode.
dcmstress_test(test_episode_sensor_model SOURCES test_sensor_model.cpp
  LIBS dcmstress::episode dcmstress::test_allocation_counter LABELS unit)
target_include_directories(test_episode_sensor_model PRIVATE ${PROJECT_SOURCE_DIR}/lib/episode/src)
# The second humanoid, its folder passed as data (its walk and push are episode files in it).
dcmstress_test(test_episode_second_robot SOURCES test_second_robot.cpp LIBS dcmstress::episode LABELS sim)
target_compile_definitions(test_episode_second_robot PRIVATE DCMSTRESS_SECOND_ROBOT="robots/icub")
# Its committed meshes are what its make_meshes.sh writes.
add_test(NAME second_robot_meshes_regenerate WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMAND bash -c
  "d=$(mktemp -d) && robots/icub/make_meshes.sh \"$d\" && diff -r \"$d\" robots/icub/meshes; s=$?; rm -rf \"$d\"; exit $s")
set_tests_properties(second_robot_meshes_regenerate PROPERTIES LABELS unit)
# The metrics' view of the true state when the controller's sensing is off it: private to lib/episode.
dcmstress_test(test_episode_truth_probe SOURCES test_truth_probe.cpp
  LIBS dcmstress::episode dcmstress::test_toro dcmstress::test_allocation_counter LABELS unit)
target_include_directories(test_episode_truth_probe PRIVATE ${PROJECT_SOURCE_DIR}/lib/episode/src)
