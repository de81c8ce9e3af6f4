# SPDX-License-Identifier: Apache-2.0
celfx_add_plugin(AutoShade SOURCES schema.cpp geometry.cpp autoshade_node.cpp LIBRARIES celfx_toon)

# The node's command-line tests (bad input through celfx, tests/). The test
# helpers (celfx_add_gtest, GTest) come from tests/, which the top level adds
# after the plugins, so the test is declared at the end of the configure.
function(celfx_autoshade_tests)
  set(CELFX_TEST_DATA "${PROJECT_SOURCE_DIR}/tests/data")
  set(CELFX_TEST_OUT "${CMAKE_BINARY_DIR}/test_output")
  set(dir "${PROJECT_SOURCE_DIR}/plugins/AutoShade/tests")
  celfx_add_gtest(test_autoshade_cli SOURCES "${dir}/test_autoshade_cli.cpp" LIBRARIES celfx_io)
  add_dependencies(test_autoshade_cli celfx celfx_plugin_AutoShade)
endfunction()
if(CELFX_BUILD_TESTS)
  cmake_language(DEFER DIRECTORY "${PROJECT_SOURCE_DIR}" CALL celfx_autoshade_tests)
endif()
