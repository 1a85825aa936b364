# Reach planning: worlds, FCL collision checking, planners, OMPL adapters.
# Included from core/CMakeLists.txt; adds to the sarbench_core target.
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)  # lowercase; variables only, no imported target

# Every .cpp of world/, planners/ and backend/ (a glob: a new planner or
# generator is one new file), except the module's files below.
set(SARBENCH_REACH_MODULE_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/world/fcl_world.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planners/ompl_solve.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/backend/reach_backend_module.cpp
)
file(GLOB SARBENCH_REACH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/world/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/planners/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/backend/*.cpp)
list(REMOVE_ITEM SARBENCH_REACH_SOURCES ${SARBENCH_REACH_MODULE_SOURCES}
     ${CMAKE_CURRENT_SOURCE_DIR}/backend/optional_module.cpp)  # in core/CMakeLists.txt
target_sources(sarbench_core PRIVATE ${SARBENCH_REACH_SOURCES})

# FCL and OMPL themselves are in a module beside libsarbench_core.so,
# loaded by reach_backend() on the first collision checker or OMPL solve:
# a process that plans no reach trial (a coverage sweep, `plan`, `report`)
# does not pay their ~20 ms of dynamic relocation. Only these three files
# see FCL/OMPL headers; the SYSTEM include keeps OMPL's (and Eigen's)
# warnings out of our -Wall build.
add_library(sarbench_reach_backend MODULE ${SARBENCH_REACH_MODULE_SOURCES})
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
