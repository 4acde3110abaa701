# Google Benchmark binaries (dcmstress_bench in cmake/dcmstress_helpers.cmake).
dcmstress_bench(bench_dcm_push_recovery SOURCES bench_dcm_push_recovery.cpp LIBS dcmstress::dcm)
dcmstress_bench(bench_dcm_reference_tick SOURCES bench_dcm_reference_tick.cpp LIBS dcmstress::dcm)
dcmstress_bench(bench_model SOURCES bench_model.cpp LIBS dcmstress::model)
target_compile_definitions(bench_model PRIVATE DCMSTRESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
