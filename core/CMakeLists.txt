# The core library: geometry, regions, coverage patterns, kinematics, metrics,
# and (from reach.cmake) 3D worlds, collision checking and planners.
# No file I/O, no CLI, no global state.
add_library(sarbench_core STATIC
  coverage/pattern.cpp
  coverage/lawnmower.cpp
  coverage/spiral_inward.cpp
  coverage/expanding_square.cpp
  path/path_metrics.cpp
  kinematics/vehicle_profile.cpp
  kinematics/speed_profile.cpp
  kinematics/mission_timing.cpp
)
target_include_directories(sarbench_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sarbench_core PUBLIC sarbench_warnings)

# Reach planning (worlds, FCL, planners, OMPL adapters) lives in its own
# file so that the coverage part builds without the heavy dependencies.
include(${CMAKE_CURRENT_SOURCE_DIR}/reach.cmake OPTIONAL)
