find_package(benchmark REQUIRED)

add_executable(bench_coverage bench_coverage.cpp)
target_link_libraries(bench_coverage PRIVATE sarbench_core benchmark::benchmark_main)

include(${CMAKE_CURRENT_SOURCE_DIR}/reach.cmake OPTIONAL)
