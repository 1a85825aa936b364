# Benchmarks of collision queries, nearest-neighbour search and planners.
# Included from bench/CMakeLists.txt (benchmark found).
add_executable(bench_reach ${CMAKE_CURRENT_SOURCE_DIR}/bench_reach.cpp ${SARBENCH_BENCH_CALIBRATION})
target_link_libraries(bench_reach PRIVATE sarbench_core benchmark::benchmark_main)
if(COMMAND sarbench_needs_reach_backend)
  sarbench_needs_reach_backend(bench_reach)
endif()

# OMPL's own tools::Benchmark on the thesis world, for bench/ompl_scaling.sh.
find_package(ompl REQUIRED)  # lowercase; variables only
list(GET OMPL_LIBRARIES 0 SARBENCH_BENCH_OMPL_LIBRARY)
add_executable(ompl_tools_benchmark ${CMAKE_CURRENT_SOURCE_DIR}/ompl_tools_benchmark.cpp)
# OMPL's headers need Eigen; /usr/include itself must not become -isystem.
set(SARBENCH_BENCH_OMPL_INCLUDES ${OMPL_INCLUDE_DIRS})
list(REMOVE_ITEM SARBENCH_BENCH_OMPL_INCLUDES /usr/include)
target_include_directories(ompl_tools_benchmark SYSTEM PRIVATE ${SARBENCH_BENCH_OMPL_INCLUDES})
target_link_libraries(ompl_tools_benchmark PRIVATE sarbench_core ${SARBENCH_BENCH_OMPL_LIBRARY})
if(COMMAND sarbench_needs_reach_backend)
  sarbench_needs_reach_backend(ompl_tools_benchmark)
endif()
