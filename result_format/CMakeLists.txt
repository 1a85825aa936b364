# The results format: the column table, result rows, CSV text and tables,
# artifact files, the results-directory layout and atomic writes. Below
# both experiments/ (which writes results) and analysis/ (which reads them).
add_library(sarbench_result_format STATIC
  columns.cpp
  result_row.cpp
  csv_text.cpp
  shortest_double.cpp
  results_table.cpp
  artifact_csv.cpp
  results_layout.cpp
)
sarbench_expose_headers(sarbench_result_format result_format)
# Dragonbox's shortest digits for the CSV reals (Debian's libfmt-dev).
find_package(fmt REQUIRED)
target_link_libraries(sarbench_result_format PUBLIC sarbench_core PRIVATE fmt::fmt)
