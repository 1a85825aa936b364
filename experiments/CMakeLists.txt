# Scenario parsing and validation, experiment kinds, sweep expansion, the
# runner and its sinks. Uses core/ and result_format/; never analysis/.
# Experiment kinds: every .cpp of kinds/ (a glob), and the list of kinds
# generated from the files named *_kind.cpp, each defining
# `const ExperimentKind& <file name>()`: adding a kind is one new file.
# (A static registrar would be dropped from this static archive with its
# unreferenced object file; the generated list references every kind.)
file(GLOB SARBENCH_KIND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kinds/*.cpp)
file(GLOB SARBENCH_KIND_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kinds/*_kind.cpp)
set(SARBENCH_KIND_DECLARATIONS "")
set(SARBENCH_KIND_POINTERS "")
foreach(file ${SARBENCH_KIND_FILES})  # sorted by name: the listing order
  get_filename_component(kind ${file} NAME_WE)
  string(APPEND SARBENCH_KIND_DECLARATIONS "const ExperimentKind& ${kind}();\n")
  string(APPEND SARBENCH_KIND_POINTERS "&${kind}(), ")
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/kinds/kind_list.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/kind_list.cpp @ONLY)
add_library(sarbench_experiments STATIC
  scenario/json_reader.cpp
  scenario/param_axes.cpp
  scenario/parse_scenario.cpp
  areas/vector_file.cpp
  areas/raster_file.cpp
  areas/raster_placement.cpp
  areas/terrain_file.cpp
  areas/area_reader.cpp
  areas/building_file.cpp
  areas/terrain_world.cpp
  ${SARBENCH_KIND_SOURCES}
  ${CMAKE_CURRENT_BINARY_DIR}/generated/kind_list.cpp
  sweep/trial_space.cpp
  runner/run_trial.cpp
  runner/runner.cpp
  runner/process_pool.cpp
  runner/summary_table.cpp
  runner/shard.cpp
  runner/interrupt.cpp
  runner/progress.cpp
  runner/resume.cpp
  runner/merge.cpp
  runner/plan.cpp
  sinks/line_file.cpp
  sinks/csv_sink.cpp
  sinks/artifact_sink.cpp
  sinks/manifest.cpp
  plugins/sha256.cpp
  plugins/plugin_loader.cpp
)
sarbench_expose_headers(sarbench_experiments experiments)
target_link_libraries(sarbench_experiments PUBLIC sarbench_core sarbench_result_format nlohmann_json::nlohmann_json
                                                  Threads::Threads ${CMAKE_DL_LIBS})
# Reach trials load the FCL/OMPL module on first use: build it beside core.
if(COMMAND sarbench_needs_reach_backend)
  sarbench_needs_reach_backend(sarbench_experiments)
endif()
# GDAL/OGR reads GIS files (areas, no-fly zones) in a module of its own,
# opened on the first file read (areas/vector_file.cpp): GDAL's hundred
# libraries are not loaded by runs that read none, nor by worker processes.
find_package(GDAL CONFIG REQUIRED)
add_library(sarbench_gis MODULE areas/ogr_reader.cpp areas/gdal_raster.cpp)
target_link_libraries(sarbench_gis PRIVATE GDAL::GDAL sarbench_warnings)
target_include_directories(sarbench_gis PRIVATE ${CMAKE_SOURCE_DIR})
set_target_properties(sarbench_gis PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} PREFIX "lib")
add_dependencies(sarbench_experiments sarbench_gis)
target_compile_definitions(sarbench_experiments PRIVATE
  SARBENCH_VERSION="${PROJECT_VERSION}" SARBENCH_GIT_COMMIT="${SARBENCH_GIT_COMMIT}")
