# Install rules, the CMake package and the Debian package.
#
#   cmake --install build --prefix P   installs
#     P/bin/sarbench                          the CLI (RUNPATH $ORIGIN/../lib)
#     P/lib/libsarbench_core.so*              the core library (planners, patterns, worlds, registries)
#     P/lib/libsarbench_reach_backend.so      its FCL and OMPL code, loaded on first use
#     P/include/sarbench/core/...             its public headers (#include "core/planners/planner.hpp")
#     P/lib/cmake/sarbench/                   find_package(sarbench CONFIG) -> sarbench::core
#     P/share/sarbench/scenarios/             shipped scenarios, schema.json and any data beside them
#     P/share/sarbench/examples/              the out-of-tree plugin example
#     P/share/man/man1/sarbench.1             the man page
#   cpack -G DEB (in the build directory)   the same as a .deb under /usr
include(CMakePackageConfigHelpers)

set(SARBENCH_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sarbench)

install(TARGETS sarbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS sarbench_gis sarbench_gis_export LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS sarbench_core EXPORT sarbenchTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# FCL and OMPL, opened by libsarbench_core.so on first use (core/backend/).
install(TARGETS sarbench_reach_backend LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# Every core header but the OMPL backend's private one (included by
# core/planners/ompl_solve.cpp only): none of them includes FCL, OMPL or
# Boost (a test checks the installed tree), so a plugin needs only
# sarbench::core.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/core/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sarbench/core
  FILES_MATCHING PATTERN "*.hpp" PATTERN "ompl_scan_neighbors.hpp" EXCLUDE)
install(FILES ${CMAKE_BINARY_DIR}/generated/core/plugin/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sarbench/core/plugin)

install(EXPORT sarbenchTargets NAMESPACE sarbench:: DESTINATION ${SARBENCH_CMAKE_INSTALL_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/sarbenchConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/sarbenchConfig.cmake INSTALL_DESTINATION ${SARBENCH_CMAKE_INSTALL_DIR})
# Exact: the host refuses a plugin built against any other version, so the
# package must not offer itself to a project that asked for another one.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/sarbenchConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY ExactVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/sarbenchConfig.cmake ${CMAKE_BINARY_DIR}/cmake/sarbenchConfigVersion.cmake
  DESTINATION ${SARBENCH_CMAKE_INSTALL_DIR})

# Everything under scenarios/: the scenarios, schema.json, and any data
# files (maps and their licences) they reference by relative path.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sarbench/scenarios)
# QGroundControl's test missions (with their licence note), which
# scenarios/qgc_missions.json reads as ../tests/data/qgc/.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/tests/data/qgc/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sarbench/tests/data/qgc)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sarbench/examples
  PATTERN "build*" EXCLUDE)
configure_file(${CMAKE_SOURCE_DIR}/app/sarbench.1.in ${CMAKE_BINARY_DIR}/sarbench.1 @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/sarbench.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# CPack: one Debian package with the CLI, the library, headers, CMake
# package, data and man page. Its Depends come from dpkg-shlibdeps (the
# Debian runtime packages of libompl, libfcl, libstdc++, ...).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME sarbench)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "sarbench")
set(CPACK_PACKAGE_CONTACT "sarbench maintainers <sarbench@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "benchmarks for UAV search-and-rescue path planning")
set(CPACK_PACKAGE_DESCRIPTION "sarbench runs coverage and target-reaching (RRT, OMPL) experiments from JSON scenarios,
writes tidy CSV results and reports, and loads user planners as plugins.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# dpkg-shlibdeps looks for libsarbench_core.so (ours, in the package) here.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${CMAKE_BINARY_DIR}/core)
# `report --html` inlines Vega from it when writing a page; nothing else needs it.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS libjs-vega)
set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR}/packages)
include(CPack)
