# Google Benchmark binaries (dcmstress_bench in cmake/dcmstress_helpers.cmake).
dcmstress_bench(bench_dcm_push_recovery SOURCES bench_dcm_push_recovery.cpp LIBS dcmstress::dcm)
dcmstress_bench(bench_dcm_reference_tick SOURCES bench_dcm_reference_tick.cpp LIBS dcmstress::dcm)
dcmstress_bench(bench_model SOURCES bench_model.cpp LIBS dcmstress::model)
target_compile_definitions(bench_model PRIVATE DCMSTRESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dcmstress_bench(bench_sim SOURCES bench_sim.cpp LIBS dcmstress::sim dcmstress::model)
target_include_directories(bench_sim PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim)
target_compile_definitions(bench_sim PRIVATE DCMSTRESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
