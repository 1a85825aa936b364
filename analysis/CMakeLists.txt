# Reading result CSVs back; reports, comparisons, exports and plots, and
# the CLI subcommands that reach them. No FCL or OMPL headers here: the
# reach plot rebuilds a trial's world through sarbench_experiments.
add_library(sarbench_analysis STATIC
  results_set.cpp
  columns.cpp
  statistics.cpp
  number_format.cpp
  latex_escape.cpp
  text_table.cpp
  report/grouping.cpp
  report/group_summary.cpp
  report/reference_values.cpp
  report/report.cpp
  report/report_tables.cpp
  report/report_markdown.cpp
  report/report_latex.cpp
  report/report_csv.cpp
  report/report_json.cpp
  compare/compare.cpp
  compare/compare_render.cpp
  export/ompl_benchmark_log.cpp
  svg/svg_document.cpp
  svg/axis_scale.cpp
  plot/plot_frame.cpp
  plot/trial_artifacts.cpp
  plot/group_labels.cpp
  plot/plot_coverage.cpp
  plot/plot_reach.cpp
  plot/plot_box.cpp
  plot/plot_success.cpp
  cli/analysis_commands.cpp
)
target_link_libraries(sarbench_analysis PUBLIC sarbench_warnings sarbench_experiments CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(sarbench_analysis PUBLIC ${CMAKE_SOURCE_DIR})

# The analysis tests live in tests/analysis.cmake; until tests/CMakeLists.txt
# includes it, build them from here.
if(SARBENCH_BUILD_TESTS AND NOT SARBENCH_ANALYSIS_TESTS_FROM_TESTS_DIR)
  include(${CMAKE_SOURCE_DIR}/tests/analysis.cmake)
endif()
