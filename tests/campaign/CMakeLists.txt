# Tests of lib/campaign; one executable per unit (dcmstress_test in cmake/dcmstress_helpers.cmake).
foreach(unit counter_random campaign_toml campaign_plan recovery_table episode_record campaign_spec
        campaign_document paired_comparison indicator_table)
  dcmstress_test(test_campaign_${unit} SOURCES test_${unit}.cpp LIBS dcmstress::campaign LABELS unit)
endforeach()
# Units that write files in tests/support's scratch folder (dcmstress::test_cli).
foreach(unit episode_journal campaign_progress merge_command)
  dcmstress_test(test_campaign_${unit} SOURCES test_${unit}.cpp LIBS dcmstress::campaign dcmstress::test_cli
    LABELS unit)
endforeach()
dcmstress_test(test_campaign_campaign_output SOURCES test_campaign_output.cpp
  LIBS dcmstress::campaign dcmstress::test_cli nlohmann_json::nlohmann_json LABELS unit)
# [table] plot = "lines": the key, the figure of a hand-made table, the file write_results writes.
dcmstress_test(test_campaign_rate_plot SOURCES test_rate_plot.cpp
  LIBS dcmstress::campaign dcmstress::test_cli nlohmann_json::nlohmann_json LABELS unit)
# write_results against the committed results folders and the in-memory tables.
dcmstress_test(test_campaign_streaming_results SOURCES test_streaming_results.cpp
  LIBS dcmstress::campaign dcmstress::test_cli nlohmann_json::nlohmann_json LABELS unit)
# TORO's assets for run_campaign_episode (an injected failure: no episode runs).
dcmstress_test(test_campaign_campaign_runner SOURCES test_campaign_runner.cpp
  LIBS dcmstress::campaign dcmstress::test_cli dcmstress::test_toro LABELS unit)
dcmstress_test(test_campaign_shared_prefix SOURCES test_shared_prefix.cpp
  LIBS dcmstress::campaign dcmstress::test_toro LABELS unit)
# Push units: conversions (TORO's scale against its URDF), [push] keys, columns.
dcmstress_test(test_campaign_push_units SOURCES test_push_units.cpp
  LIBS dcmstress::campaign dcmstress::test_toro PkgConfig::URDFDOM LABELS unit)
# Runs the built CLI on small real campaigns.
dcmstress_cli_test(test_campaign_cli_run SOURCES test_cli_run.cpp)
# Journals, locks and failed writes through the CLI.
dcmstress_cli_test(test_campaign_cli_reliability SOURCES test_cli_reliability.cpp)
# The reduced model (--engine lip) through the CLI.
dcmstress_cli_test(test_campaign_cli_lip SOURCES test_cli_lip.cpp)
dcmstress_cli_test(test_campaign_cli_controller SOURCES test_cli_controller.cpp)
# Pushes given in delta_v against impulses, and folders from before the push units, through the CLI.
dcmstress_cli_test(test_campaign_cli_push_units SOURCES test_cli_push_units.cpp)
# Gait parameters and walk-only campaigns through the CLI.
dcmstress_cli_test(test_campaign_cli_gait SOURCES test_cli_gait.cpp)
# Shared prefixes against unshared runs through the CLI.
dcmstress_cli_test(test_campaign_cli_shared_prefix SOURCES test_cli_shared_prefix.cpp)
# The same under mpirun, when this build has the MPI executor.
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  dcmstress_cli_test(test_campaign_cli_mpi SOURCES test_cli_mpi.cpp)
  target_compile_definitions(test_campaign_cli_mpi PRIVATE MPIRUN="${MPIEXEC_EXECUTABLE}")
  # Open MPI never frees what MPI_Init allocates in its plugins, and unloads the
  # plugins before exit, so LeakSanitizer cannot be told to skip those frames
  # alone: leak checking is off for this test only (docs/reliability.md). The
  # other CLI tests run the same code without MPI, leak checking on.
  if(DCMSTRESS_SANITIZE)
    set_tests_properties(test_campaign_cli_mpi PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endif()
endif()
# Gait parameters of campaign files (their four forms, combinations, draws, columns, tables, walk-only campaigns).
dcmstress_test(test_campaign_gait_parameters SOURCES test_gait_parameters.cpp
  LIBS dcmstress::campaign nlohmann_json::nlohmann_json LABELS unit)
# World parameters of campaign files ([ground], [obstacle], [model], [sensing]: forms, columns, draws, seeds, tables).
dcmstress_test(test_campaign_world_parameters SOURCES test_world_parameters.cpp
  LIBS dcmstress::campaign nlohmann_json::nlohmann_json LABELS unit)
# World parameters through the CLI (columns, parallelism, shards, resume, located errors).
dcmstress_cli_test(test_campaign_cli_world SOURCES test_cli_world.cpp)
