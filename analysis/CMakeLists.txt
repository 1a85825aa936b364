# Reading result CSVs back; reports, comparisons, exports and plots. Uses
# core/ and result_format/; never experiments/ (the CLI in app/ hands the
# plots a trial's scene). No FCL or OMPL headers here.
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
  report/latex_width.cpp
  report/latex_table.cpp
  report/paper_table.cpp
  report/report_latex.cpp
  report/report_csv.cpp
  report/report_json.cpp
  report/report_html.cpp
  report/vega_bundle.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/html_page_files.cpp
  compare/compare.cpp
  compare/compare_render.cpp
  export/ompl_benchmark_log.cpp
  mission/mission_gis.cpp
  svg/svg_document.cpp
  svg/axis_scale.cpp
  svg/text_metrics.cpp
  svg/png_image.cpp
  plot/plot_frame.cpp
  plot/trial_artifacts.cpp
  plot/group_labels.cpp
  plot/plot_coverage.cpp
  plot/prior_layer.cpp
  plot/terrain_layer.cpp
  plot/plot_profile.cpp
  plot/plot_reach.cpp
  plot/terrain_mesh_layer.cpp
  plot/plot_box.cpp
  plot/plot_success.cpp
  plot/plot_progress.cpp
  plot/plot_pos.cpp
  plot/plot_energy.cpp
)
# The results page's template (report/html/), compiled in: the binary
# needs no data directory to write a page.
set(html_page_sources ${CMAKE_CURRENT_SOURCE_DIR}/report/html/page.html
                      ${CMAKE_CURRENT_SOURCE_DIR}/report/html/page.css
                      ${CMAKE_CURRENT_SOURCE_DIR}/report/html/page.js)
string(JOIN "," html_page_list ${html_page_sources})
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/html_page_files.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/html_page_files.cpp
          -DNAMES=page_html,page_css,page_js -DFILES=${html_page_list}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${html_page_sources} ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the results page template"
  VERBATIM)
sarbench_expose_headers(sarbench_analysis analysis)
find_package(ZLIB REQUIRED)  # a hillshade's PNG (svg/png_image.cpp)
target_link_libraries(sarbench_analysis PRIVATE ZLIB::ZLIB)
target_link_libraries(sarbench_analysis PUBLIC sarbench_core sarbench_result_format nlohmann_json::nlohmann_json
                                         ${CMAKE_DL_LIBS})
# GeoJSON and KML mission exports through GDAL/OGR, in a module of their
# own opened on the first such export (mission/mission_gis.cpp), as the
# areas reader's libsarbench_gis.so is: no other command loads GDAL.
find_package(GDAL CONFIG REQUIRED)
add_library(sarbench_gis_export MODULE mission/ogr_mission_writer.cpp)
target_link_libraries(sarbench_gis_export PRIVATE GDAL::GDAL sarbench_warnings)
target_include_directories(sarbench_gis_export PRIVATE ${CMAKE_SOURCE_DIR})
set_target_properties(sarbench_gis_export PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} PREFIX "lib")
add_dependencies(sarbench_analysis sarbench_gis_export)
