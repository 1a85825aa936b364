# The core library: geometry, regions, coverage patterns, kinematics, metrics,
# and (from reach.cmake) 3D worlds, collision checking and planners.
# No file I/O, no CLI, no global state.
find_package(Boost REQUIRED)  # Boost.Geometry (header-only) for exact coverage

add_library(sarbench_core STATIC
  params/param_info.cpp
  region/region.cpp
  region/search_area.cpp
  geo/local_frame.cpp
  coverage/swaths.cpp
  coverage/route.cpp
  coverage/transit.cpp
  coverage/canonical_frame.cpp
  coverage/lawnmower.cpp
  coverage/spiral_inward.cpp
  coverage/expanding_square.cpp
  coverage/sector_search.cpp
  coverage/pattern_registry.cpp
  coverage/swept_coverage.cpp
  coverage/camera.cpp
  path/path_metrics.cpp
  kinematics/vehicle_profile.cpp
  kinematics/speed_profile.cpp
  kinematics/mission_timing.cpp
)
sarbench_expose_headers(sarbench_core core)
target_link_libraries(sarbench_core PUBLIC sarbench_warnings)
# Only swept_coverage.cpp and search_area.cpp include Boost.Geometry.
target_include_directories(sarbench_core SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})
# GeographicLib (Debian libgeographiclib-dev): the local ENU frame and
# geodesic areas, behind core/geo/local_frame.hpp.
find_library(GEOGRAPHICLIB_LIBRARY NAMES Geographic GeographicLib REQUIRED)
find_path(GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/LocalCartesian.hpp REQUIRED)
target_include_directories(sarbench_core SYSTEM PRIVATE ${GEOGRAPHICLIB_INCLUDE_DIR})
target_link_libraries(sarbench_core PRIVATE ${GEOGRAPHICLIB_LIBRARY})

# Reach planning (worlds, FCL, planners, OMPL adapters) lives in its own
# file so that the coverage part builds without the heavy dependencies.
include(${CMAKE_CURRENT_SOURCE_DIR}/reach.cmake OPTIONAL)
