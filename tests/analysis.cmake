# Tests of the analysis subcommands (report, compare, export, plot).
# Included from analysis/CMakeLists.txt (and, later, tests/CMakeLists.txt);
# the guard makes a second include a no-op.
if(TARGET sarbench_analysis_tests)
  return()
endif()
enable_testing()
find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(sarbench_analysis_tests
  ${CMAKE_SOURCE_DIR}/tests/analysis/test_statistics.cpp
  ${CMAKE_SOURCE_DIR}/tests/analysis/test_results_set.cpp
  ${CMAKE_SOURCE_DIR}/tests/analysis/test_report.cpp
  ${CMAKE_SOURCE_DIR}/tests/analysis/test_report_html.cpp
  ${CMAKE_SOURCE_DIR}/tests/analysis/test_report_latex.cpp
  ${CMAKE_SOURCE_DIR}/tests/analysis/test_compare.cpp
  ${CMAKE_SOURCE_DIR}/tests/analysis/test_ompl_export.cpp
  ${CMAKE_SOURCE_DIR}/tests/analysis/test_svg.cpp
)
target_link_libraries(sarbench_analysis_tests PRIVATE sarbench_analysis Catch2::Catch2WithMain)
target_compile_definitions(sarbench_analysis_tests PRIVATE
  SARBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SARBENCH_BINARY="$<TARGET_FILE:sarbench>")
catch_discover_tests(sarbench_analysis_tests TEST_PREFIX "analysis: ")

# End-to-end scripts: real scenarios through the CLI.
add_test(NAME analysis_cli_report
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/analysis/report_cli.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
add_test(NAME analysis_compare_resumed
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/analysis/compare_resumed.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR}/tests/data/resume_reach.json)
set_tests_properties(analysis_compare_resumed PROPERTIES PASS_REGULAR_EXPRESSION "ok: compare of a resumed run")
add_test(NAME analysis_cli_bad_input
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/analysis/bad_input.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
add_test(NAME analysis_ompl_benchmark_statistics
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/analysis/ompl_statistics.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
add_test(NAME analysis_plots_svg
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/analysis/plots_svg.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
add_test(NAME analysis_plots_text_layout
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/analysis/plots_text_layout.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
add_test(NAME analysis_plots_formats
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/analysis/plots_formats.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
add_test(NAME analysis_old_release
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/analysis/old_release.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
add_test(NAME analysis_html_page
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/analysis/html_page.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
add_test(NAME analysis_latex_compiles
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/analysis/latex_compiles.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
# Exit 77: a tool is missing and cannot be installed (no root).
set_tests_properties(analysis_latex_compiles analysis_ompl_benchmark_statistics analysis_plots_svg analysis_html_page
                     analysis_plots_formats
  PROPERTIES SKIP_RETURN_CODE 77)
