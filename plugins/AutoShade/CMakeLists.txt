# SPDX-License-Identifier: Apache-2.0
# The geometry comes from core/autoshade; without it (a tree where that
# module is absent) the node still relights a Normals clip.
set(autoshade_libs celfx_toon)
if(TARGET celfx_autoshade AND EXISTS "${PROJECT_SOURCE_DIR}/core/autoshade/autoshade.h")
  list(APPEND autoshade_libs celfx_autoshade)
endif()
celfx_add_plugin(AutoShade SOURCES schema.cpp geometry.cpp autoshade_node.cpp LIBRARIES ${autoshade_libs})
if("celfx_autoshade" IN_LIST autoshade_libs)
  target_compile_definitions(celfx_plugin_AutoShade PRIVATE CELFX_HAVE_AUTOSHADE_CORE=1)
endif()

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
