# An out-of-tree sarbench plugin: built against an *installed* sarbench
# (cmake --install, or the .deb), never against the source tree.
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<sarbench prefix>   (not needed for /usr)
#   cmake --build build
#   sarbench run build/scenario.json
cmake_minimum_required(VERSION 3.20)
project(external_planner VERSION 1.0.0 LANGUAGES CXX)

find_package(sarbench CONFIG REQUIRED)

# A plugin is a MODULE library linked to sarbench::core (the helper
# sarbench_add_plugin(straight_line_planner straight_line_planner.cpp) does
# the same). sarbench::core brings the include directory and C++20.
add_library(straight_line_planner MODULE straight_line_planner.cpp)
target_link_libraries(straight_line_planner PRIVATE sarbench::core)
target_compile_options(straight_line_planner PRIVATE -Wall -Wextra -Wpedantic)
# The version the plugin declares; it is recorded in manifests and enters
# the seeds of this planner's trials (another version, other seeds).
set(STRAIGHT_LINE_PLANNER_VERSION "${PROJECT_VERSION}" CACHE STRING "Version the plugin declares")
target_compile_definitions(straight_line_planner PRIVATE PLUGIN_VERSION="${STRAIGHT_LINE_PLANNER_VERSION}")

# The scenario lists the plugin relative to itself: next to the module.
configure_file(scenario.json ${CMAKE_CURRENT_BINARY_DIR}/scenario.json COPYONLY)
