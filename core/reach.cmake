# Reach planning: worlds, FCL collision checking, planners, OMPL adapters.
# Included from core/CMakeLists.txt; adds to the sarbench_core target.
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)  # lowercase; variables only, no imported target

target_sources(sarbench_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/world/collision_checker.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/thesis_world.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/world_generators.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/generator_registry.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planners/planner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planners/move_vectors.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planners/nearest_neighbor_index.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planners/search_tree.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planners/goal_connection.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planners/thesis_walk.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planners/rrt_planner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planners/ompl_planner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planners/planner_registry.cpp
)

# Only the two .cpp files that need them see FCL/OMPL headers at all; the
# SYSTEM include keeps OMPL's (and Eigen's) warnings out of our -Wall build.
target_include_directories(sarbench_core SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
# OMPL_LIBRARIES lists boost .so files that Debian ships only in -dev
# packages; libompl.so (the first entry) already links boost at run time.
list(GET OMPL_LIBRARIES 0 SARBENCH_OMPL_LIBRARY)
# PRIVATE: sarbench_core is shared, so nothing that links it (the CLI, the
# tests, plugins) sees or links FCL or OMPL.
target_link_libraries(sarbench_core PRIVATE fcl ${SARBENCH_OMPL_LIBRARY})
