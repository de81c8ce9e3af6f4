# SPDX-License-Identifier: Apache-2.0
# OpenFX tests: the host library against a C plugin (host/, c_plugin/), the
# adapter's own tests when present, and every built bundle (bundles/).
set(CELFX_TEST_PLUGIN_DIR "${CMAKE_BINARY_DIR}/test_plugins")
add_subdirectory(c_plugin)
add_subdirectory(host)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/adapter/CMakeLists.txt)
  add_subdirectory(adapter)
endif()
add_subdirectory(bundles)
add_subdirectory(natron)
