# The results CSV reader is shared by resume (here) and analysis/.
add_library(sarbench_results_csv STATIC ${CMAKE_SOURCE_DIR}/analysis/results_table.cpp)
target_include_directories(sarbench_results_csv PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sarbench_results_csv PUBLIC sarbench_warnings)

# Scenario parsing and validation, sweep expansion, the runner, sinks.
add_library(sarbench_experiments STATIC
  scenario/json_reader.cpp
  scenario/parse_scenario.cpp
  scenario/parse_reach.cpp
  sweep/trial_space.cpp
  runner/run_trial.cpp
  runner/runner.cpp
  runner/summary_table.cpp
  runner/shard.cpp
  runner/interrupt.cpp
  runner/progress.cpp
  runner/resume.cpp
  runner/merge.cpp
  runner/plan.cpp
  sinks/line_file.cpp
  sinks/csv_writer.cpp
  sinks/manifest.cpp
)
target_link_libraries(sarbench_experiments PUBLIC sarbench_core sarbench_results_csv nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(sarbench_experiments PRIVATE
  SARBENCH_VERSION="${PROJECT_VERSION}" SARBENCH_GIT_COMMIT="${SARBENCH_GIT_COMMIT}")

add_executable(sarbench cli/main.cpp)
target_link_libraries(sarbench PRIVATE sarbench_experiments sarbench_analysis CLI11::CLI11)
