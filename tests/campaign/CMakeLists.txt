# Tests of campaign; one executable per unit (dcmstress_test in cmake/dcmstress_helpers.cmake).
dcmstress_test(test_campaign_footstep_csv SOURCES test_footstep_csv.cpp LIBS dcmstress::campaign LABELS unit)
dcmstress_test(test_campaign_robot_config SOURCES test_robot_config.cpp LIBS dcmstress::campaign)
dcmstress_test(test_campaign_episode_walking SOURCES test_episode_walking.cpp LIBS dcmstress::campaign LABELS sim)
dcmstress_test(test_campaign_episode_push SOURCES test_episode_push.cpp LIBS dcmstress::campaign LABELS sim)
dcmstress_test(test_campaign_episode_stumble SOURCES test_episode_stumble.cpp LIBS dcmstress::campaign LABELS sim)
foreach(unit counter_random campaign_toml campaign_plan recovery_table baseline_check)
  dcmstress_test(test_campaign_${unit} SOURCES test_${unit}.cpp LIBS dcmstress::campaign LABELS unit)
endforeach()
# Runs the built CLI on small real campaigns.
dcmstress_test(test_campaign_cli_run SOURCES test_cli_run.cpp LABELS campaign)
target_include_directories(test_campaign_cli_run PRIVATE ${PROJECT_SOURCE_DIR}/tests/apps)
target_compile_definitions(test_campaign_cli_run PRIVATE DCMSTRESS_EXE="$<TARGET_FILE:dcmstress>")
add_dependencies(test_campaign_cli_run dcmstress)
# The same under mpirun, when this build has the MPI executor.
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  dcmstress_test(test_campaign_cli_mpi SOURCES test_cli_mpi.cpp LABELS campaign)
  target_include_directories(test_campaign_cli_mpi PRIVATE ${PROJECT_SOURCE_DIR}/tests/apps)
  target_compile_definitions(test_campaign_cli_mpi PRIVATE DCMSTRESS_EXE="$<TARGET_FILE:dcmstress>"
                             MPIRUN="${MPIEXEC_EXECUTABLE}")
  add_dependencies(test_campaign_cli_mpi dcmstress)
endif()
