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
  ${CMAKE_CURRENT_SOURCE_DIR}/backend/reach_backend.cpp
)

# FCL and OMPL themselves are in a module beside libsarbench_core.so,
# loaded by reach_backend() on the first collision checker or OMPL solve:
# a process that plans no reach trial (a coverage sweep, `plan`, `report`)
# does not pay their ~20 ms of dynamic relocation. Only these three files
# see FCL/OMPL headers; the SYSTEM include keeps OMPL's (and Eigen's)
# warnings out of our -Wall build.
add_library(sarbench_reach_backend MODULE
  ${CMAKE_CURRENT_SOURCE_DIR}/world/fcl_world.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planners/ompl_solve.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/backend/reach_backend_module.cpp
)
set_target_properties(sarbench_reach_backend PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}  # beside libsarbench_core.so
  CXX_VISIBILITY_PRESET hidden)
target_include_directories(sarbench_reach_backend SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
# OMPL_LIBRARIES lists boost .so files that Debian ships only in -dev
# packages; libompl.so (the first entry) already links boost at run time.
list(GET OMPL_LIBRARIES 0 SARBENCH_OMPL_LIBRARY)
target_link_libraries(sarbench_reach_backend PRIVATE sarbench_core fcl ${SARBENCH_OMPL_LIBRARY})
target_compile_options(sarbench_reach_backend PRIVATE -fno-semantic-interposition)
# Whatever links sarbench_core may construct a CollisionChecker: such
# targets depend on this one so that it is built beside the library
# (sarbench_needs_reach_backend(target)).
function(sarbench_needs_reach_backend target)
  add_dependencies(${target} sarbench_reach_backend)
endfunction()
