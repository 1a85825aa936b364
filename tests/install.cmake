# Install rules, the CMake package, plugins and the .deb (tests/install/).
# Both use the current build: `cmake --install` / `cpack` of this build dir.
add_test(NAME install_and_plugin
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_and_plugin.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
add_test(NAME deb_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_package.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install_and_plugin deb_package PROPERTIES LABELS install TIMEOUT 600 SKIP_RETURN_CODE 77)
# cpack and cmake --install both write install_manifest*.txt in the build dir.
set_tests_properties(install_and_plugin deb_package PROPERTIES RESOURCE_LOCK sarbench_install)
