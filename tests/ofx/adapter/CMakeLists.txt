# SPDX-License-Identifier: Apache-2.0
# Tests of the plugin-side OFX adapter (ofx_support/plugin).
#
# The test bundle CelfxAdapterTest holds test-only effects (probe.h). It is
# laid out like a celfx_add_plugin() bundle but lands in
# ${CELFX_TEST_PLUGIN_DIR} (${CMAKE_BINARY_DIR}/test_plugins), never among
# the real bundles nor on install.
if(NOT DEFINED CELFX_TEST_PLUGIN_DIR)
  set(CELFX_TEST_PLUGIN_DIR "${CMAKE_BINARY_DIR}/test_plugins")
endif()
set(adapter_bundle "${CELFX_TEST_PLUGIN_DIR}/CelfxAdapterTest.ofx.bundle")
add_library(celfx_test_bundle_adapter MODULE probe_effect.cpp)
celfx_warnings(celfx_test_bundle_adapter)
celfx_module_headers(celfx_test_bundle_adapter tests)  # tests/ofx/adapter/probe.h
target_link_libraries(celfx_test_bundle_adapter PRIVATE celfx_ofx_plugin)
set_target_properties(celfx_test_bundle_adapter PROPERTIES
  PREFIX "" OUTPUT_NAME "CelfxAdapterTest" SUFFIX ".ofx"
  LIBRARY_OUTPUT_DIRECTORY "${adapter_bundle}/Contents/Linux-x86-64"
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(celfx_test_bundle_adapter PRIVATE
  "-Wl,--version-script=${CELFX_OFX_VERSION_SCRIPT}" "-Wl,--no-undefined")
set(CELFX_BUNDLE_NAME "CelfxAdapterTest")
configure_file("${CELFX_INFO_PLIST_IN}" "${adapter_bundle}/Contents/Info.plist" @ONLY)

# Pixel formats and coordinates, on the adapter's internals.
celfx_add_gtest(celfx_ofx_adapter_unit_test
  SOURCES pixels_test.cpp
  LIBRARIES celfx_ofx_plugin)

# The test bundle driven through the real host.
celfx_add_gtest(celfx_ofx_adapter_test
  SOURCES adapter_test.cpp
  LIBRARIES celfx_ofx_host celfx_ofx_abi celfx_effect Threads::Threads)  # it includes core/effect/effect.h
target_compile_definitions(celfx_ofx_adapter_test PRIVATE CELFX_ADAPTER_TEST_BUNDLE="${adapter_bundle}")
add_dependencies(celfx_ofx_adapter_test celfx_test_bundle_adapter)
