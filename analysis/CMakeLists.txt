# Reading result CSVs back; reports, comparisons, exports and plots, and
# the CLI subcommands that reach them.
add_library(sarbench_analysis STATIC
  results_table.cpp
  cli/analysis_commands.cpp
)
target_link_libraries(sarbench_analysis PUBLIC sarbench_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(sarbench_analysis PUBLIC ${CMAKE_SOURCE_DIR})
