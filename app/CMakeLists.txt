# The sarbench command line: the only place that knows every command, and
# so the only target that links both experiments/ and analysis/.
add_executable(sarbench
  main.cpp
  analysis_commands.cpp
  trial_scenes.cpp
  figure_format.cpp
  registry_listing.cpp
  debug_faults.cpp
)
target_link_libraries(sarbench PRIVATE sarbench_experiments sarbench_analysis CLI11::CLI11)
target_include_directories(sarbench PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(sarbench PRIVATE SARBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Installed as <prefix>/bin/sarbench, it finds <prefix>/lib/libsarbench_core.so.
set_target_properties(sarbench PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
