# Google Benchmark binaries (dcmstress_bench in cmake/dcmstress_helpers.cmake).
# TORO comes from tests/support (dcmstress::test_toro), also without the tests.
if(NOT TARGET dcmstress_test_toro)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_BINARY_DIR}/tests/support)
endif()
dcmstress_bench(bench_dcm_push_recovery SOURCES bench_dcm_push_recovery.cpp LIBS dcmstress::dcm)
dcmstress_bench(bench_dcm_reference_tick SOURCES bench_dcm_reference_tick.cpp LIBS dcmstress::dcm)
dcmstress_bench(bench_model SOURCES bench_model.cpp LIBS dcmstress::model dcmstress::test_toro)
target_compile_definitions(bench_model PRIVATE DCMSTRESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dcmstress_bench(bench_sim SOURCES bench_sim.cpp LIBS dcmstress::sim dcmstress::model dcmstress::test_toro)
target_include_directories(bench_sim PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim)
target_compile_definitions(bench_sim PRIVATE DCMSTRESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dcmstress_bench(bench_control_tick SOURCES bench_control_tick.cpp LIBS dcmstress::episode dcmstress::test_toro)
target_compile_definitions(bench_control_tick PRIVATE DCMSTRESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
