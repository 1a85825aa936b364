find_package(benchmark REQUIRED)

# Every program carries BM_Calibration, the yardstick the regression checker
# divides by within one run.
set(SARBENCH_BENCH_CALIBRATION ${CMAKE_CURRENT_SOURCE_DIR}/bench_calibration.cpp)

add_executable(bench_coverage bench_coverage.cpp ${SARBENCH_BENCH_CALIBRATION})
target_link_libraries(bench_coverage PRIVATE sarbench_core benchmark::benchmark_main)

add_executable(bench_search bench_search.cpp ${SARBENCH_BENCH_CALIBRATION})
target_link_libraries(bench_search PRIVATE sarbench_core benchmark::benchmark_main)

add_executable(bench_runner bench_runner.cpp ${SARBENCH_BENCH_CALIBRATION})
target_link_libraries(bench_runner PRIVATE sarbench_experiments benchmark::benchmark_main)
target_compile_definitions(bench_runner PRIVATE SARBENCH_SCENARIOS_DIR="${CMAKE_SOURCE_DIR}/scenarios")

include(${CMAKE_CURRENT_SOURCE_DIR}/reach.cmake OPTIONAL)

# The regression checker's own tests, on synthetic benchmark JSON.
# Debian's python3 (stdlib only) first, not one from a user's PATH.
find_program(SARBENCH_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(SARBENCH_PYTHON3 python3)
if(SARBENCH_BUILD_TESTS AND SARBENCH_PYTHON3)
  add_test(NAME bench_check_regression
           COMMAND ${SARBENCH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_regression.py)
endif()
