# The core library: geometry, regions, coverage patterns, kinematics, metrics,
# and (from reach.cmake) 3D worlds, collision checking and planners.
# No file I/O, no CLI; the only global state is the registries, which
# plugins append to, and the optional modules opened on first use
# (backend/: GDAL's readers and writers, the FCL/OMPL reach backend).
find_package(Boost REQUIRED)  # Boost.Geometry (header-only) for exact coverage

# SHARED: the executable and every plugin (a MODULE linked to
# sarbench::core) must see one instance of the registries, so core is one
# libsarbench_core.so that both load. Boost stays PRIVATE to it; FCL and
# OMPL are in its module libsarbench_reach_backend.so (reach.cmake).
# Every .cpp of these folders, found by a glob (CONFIGURE_DEPENDS:
# a new file is picked up at the next build): adding a pattern is one new
# file in coverage/ (it registers itself, core/params/registry.hpp).
# reach.cmake adds world/, planners/ and backend/.
set(SARBENCH_CORE_FOLDERS plugin params region geo terrain mission coverage path geometry kinematics energy search fleet
                          flight)
set(SARBENCH_CORE_SOURCES)
foreach(folder ${SARBENCH_CORE_FOLDERS})
  file(GLOB folder_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  list(APPEND SARBENCH_CORE_SOURCES ${folder_sources})
endforeach()
add_library(sarbench_core SHARED ${SARBENCH_CORE_SOURCES}
  backend/optional_module.cpp
)
sarbench_expose_headers(sarbench_core core)
add_library(sarbench::core ALIAS sarbench_core)
set_target_properties(sarbench_core PROPERTIES
  EXPORT_NAME core
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# Calls inside the library bind locally (no PLT indirection, inlining
# allowed), so the shared build is as fast as the static one was.
target_compile_options(sarbench_core PRIVATE -fno-semantic-interposition)
# The public headers are C++20 (std::span, designated initialisers):
# plugins get the standard with the target.
target_compile_features(sarbench_core PUBLIC cxx_std_20)
# The version and plugin-ABI header, generated into its own include root.
configure_file(plugin/version.hpp.in ${CMAKE_BINARY_DIR}/generated/core/plugin/version.hpp @ONLY)
target_include_directories(sarbench_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sarbench>)
# The warnings are for this project's own code, not for plugins.
target_link_libraries(sarbench_core PUBLIC $<BUILD_INTERFACE:sarbench_warnings>)
# Only search_area.cpp includes Boost.Geometry (difference, buffer).
target_include_directories(sarbench_core SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})
# GeographicLib (Debian libgeographiclib-dev): the local ENU frame and
# geodesic areas, behind core/geo/local_frame.hpp.
find_library(GEOGRAPHICLIB_LIBRARY NAMES Geographic GeographicLib REQUIRED)
find_path(GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/LocalCartesian.hpp REQUIRED)
target_include_directories(sarbench_core SYSTEM PRIVATE ${GEOGRAPHICLIB_INCLUDE_DIR})
target_link_libraries(sarbench_core PRIVATE ${GEOGRAPHICLIB_LIBRARY})
# nlohmann-json (header-only) parses and writes QGroundControl .plan text
# (mission/mission_files.cpp).
target_link_libraries(sarbench_core PRIVATE nlohmann_json::nlohmann_json)
# dlopen: the optional modules (GIS, FCL/OMPL) open on first use.
target_link_libraries(sarbench_core PRIVATE ${CMAKE_DL_LIBS})

# Reach planning (worlds, FCL, planners, OMPL adapters) lives in its own
# file so that the coverage part builds without the heavy dependencies.
include(${CMAKE_CURRENT_SOURCE_DIR}/reach.cmake OPTIONAL)
