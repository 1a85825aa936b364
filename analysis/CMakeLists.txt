# Reading result CSVs back: used by tests now, by report/compare/export later.
add_library(sarbench_analysis STATIC results_table.cpp)
target_link_libraries(sarbench_analysis PUBLIC sarbench_warnings)
target_include_directories(sarbench_analysis PUBLIC ${CMAKE_SOURCE_DIR})
