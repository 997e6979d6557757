# Micro-benchmarks (Google Benchmark); whole-scene throughput is `plate-load bench`.
add_executable(subgrade-microbench micro_bench.cpp)
target_link_libraries(subgrade-microbench PRIVATE subgrade_world benchmark::benchmark)
subgrade_warnings(subgrade-microbench)
set_target_properties(subgrade-microbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Bullet's dynamics world against the project's own step (README: why subgrade integrates itself).
add_executable(subgrade-bullet-dynamics-bench bullet_dynamics_bench.cpp)
target_link_libraries(subgrade-bullet-dynamics-bench PRIVATE subgrade_world PkgConfig::BULLET benchmark::benchmark)
subgrade_warnings(subgrade-bullet-dynamics-bench)
set_target_properties(subgrade-bullet-dynamics-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Bullet's sweep and prune against its dynamic AABB tree for the Verlet-list rebuilds (README, "Speed").
add_executable(subgrade-broadphase-bench broadphase_bench.cpp)
target_link_libraries(subgrade-broadphase-bench PRIVATE subgrade_scenarios PkgConfig::BULLET benchmark::benchmark)
subgrade_warnings(subgrade-broadphase-bench)
set_target_properties(subgrade-broadphase-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
