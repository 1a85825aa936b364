# Benchmarks of collision queries, nearest-neighbour search and planners.
# Included from bench/CMakeLists.txt (benchmark found).
add_executable(bench_reach ${CMAKE_CURRENT_SOURCE_DIR}/bench_reach.cpp ${SARBENCH_BENCH_CALIBRATION})
target_link_libraries(bench_reach PRIVATE sarbench_core benchmark::benchmark_main)
