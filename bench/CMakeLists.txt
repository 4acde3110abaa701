# Google Benchmark binaries (dcmstress_bench in cmake/dcmstress_helpers.cmake).
