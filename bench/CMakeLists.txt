# Micro-benchmarks (Google Benchmark); whole-scene throughput is `plate-load bench`.
add_executable(subgrade-microbench micro_bench.cpp)
target_link_libraries(subgrade-microbench PRIVATE subgrade_world benchmark::benchmark)
subgrade_warnings(subgrade-microbench)
set_target_properties(subgrade-microbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
