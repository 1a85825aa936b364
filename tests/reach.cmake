# Tests of worlds, collision checking and planners.
# Included from tests/CMakeLists.txt (Catch2 found, include(Catch) done).
add_executable(sarbench_reach_tests
  ${CMAKE_CURRENT_SOURCE_DIR}/reach/test_move_vectors.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reach/test_nearest_neighbor_index.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reach/test_collision_checker.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reach/test_building_world.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reach/test_terrain_world.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reach/test_world_generators.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reach/test_planner_registry.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reach/test_thesis_walk.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reach/test_planner_paths.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reach/test_planner_determinism.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reach/test_planner_limits.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reach/test_ompl_planner_catalogue.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reach/test_anytime_planners.cpp
)
# Shared test helpers (support/).
target_include_directories(sarbench_reach_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sarbench_reach_tests PRIVATE sarbench_core Catch2::Catch2WithMain Threads::Threads)
if(COMMAND sarbench_needs_reach_backend)
  sarbench_needs_reach_backend(sarbench_reach_tests)
endif()
catch_discover_tests(sarbench_reach_tests)
