cmake_minimum_required(VERSION 3.20)
project(sarbench VERSION 0.1.0 LANGUAGES CXX)

# Release unless told otherwise: sweeps and benchmarks are meaningless in Debug.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The executable lands at build/sarbench, as the README promises.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(SARBENCH_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SARBENCH_BUILD_TESTS "Build the Catch2 tests" ON)
option(SARBENCH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SARBENCH_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

add_library(sarbench_warnings INTERFACE)
target_compile_options(sarbench_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(SARBENCH_SANITIZE)
  target_compile_options(sarbench_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(sarbench_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(SARBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SARBENCH_FUZZ needs clang: configure with CXX=clang++")
  endif()
  # Coverage instrumentation everywhere; the fuzzer main only in the target.
  target_compile_options(sarbench_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  target_link_options(sarbench_warnings INTERFACE -fsanitize=address,undefined)
endif()

include(GNUInstallDirs)

find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Git commit for manifests; read at configure time, no network involved.
execute_process(COMMAND git rev-parse HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE SARBENCH_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SARBENCH_GIT_COMMIT)
  set(SARBENCH_GIT_COMMIT "unknown")
endif()

# Each library exposes only its own folder to its dependants: the sources
# include "core/...", "experiments/..." from the repository root, but a
# target sees a folder only through a per-library include root holding a
# link to it. An include of a library the target does not link (analysis
# reaching into experiments, say) then fails to compile.
function(sarbench_expose_headers target folder)
  set(root ${CMAKE_BINARY_DIR}/include_roots/${folder})
  file(MAKE_DIRECTORY ${root})
  if(NOT EXISTS ${root}/${folder})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}>)
endfunction()

add_subdirectory(core)
add_subdirectory(result_format)
add_subdirectory(experiments)
add_subdirectory(analysis)
add_subdirectory(app)
# Install rules, the CMake package (sarbench::core) and CPack (.deb).
include(cmake/install.cmake)

if(SARBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SARBENCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
