# Tests of lib/campaign; one executable per unit (dcmstress_test in cmake/dcmstress_helpers.cmake).
foreach(unit counter_random campaign_toml campaign_plan recovery_table)
  dcmstress_test(test_campaign_${unit} SOURCES test_${unit}.cpp LIBS dcmstress::campaign LABELS unit)
endforeach()
# Runs the built CLI on small real campaigns.
dcmstress_cli_test(test_campaign_cli_run SOURCES test_cli_run.cpp)
# The same under mpirun, when this build has the MPI executor.
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  dcmstress_cli_test(test_campaign_cli_mpi SOURCES test_cli_mpi.cpp)
  target_compile_definitions(test_campaign_cli_mpi PRIVATE MPIRUN="${MPIEXEC_EXECUTABLE}")
endif()
