# SPDX-License-Identifier: Apache-2.0
# The geometry comes from core/autoshade; without it (a tree where that
# module is absent) the node still relights a Normals clip.
add_library(celfx_autoshade_node STATIC schema.cpp geometry.cpp autoshade_node.cpp)
celfx_warnings(celfx_autoshade_node)
target_link_libraries(celfx_autoshade_node PUBLIC celfx_toon celfx_effect celfx_algo celfx_image)
celfx_module_headers(celfx_autoshade_node plugins/AutoShade)
if(TARGET celfx_autoshade AND EXISTS "${PROJECT_SOURCE_DIR}/core/autoshade/autoshade.h")
  target_link_libraries(celfx_autoshade_node PUBLIC celfx_autoshade)
  target_compile_definitions(celfx_autoshade_node PRIVATE CELFX_HAVE_AUTOSHADE_CORE=1)
endif()
celfx_add_plugin(AutoShade SOURCES bundle.cpp LIBRARIES celfx_autoshade_node)

# The node's tests (tests/): the effect driven directly (tiles, threads,
# region actions, abort) and through celfx (bad input). The test helpers
# (celfx_add_gtest, GTest) come from tests/, which the top level adds after
# the plugins, so the tests are declared at the end of the configure.
function(celfx_autoshade_tests)
  set(CELFX_TEST_DATA "${PROJECT_SOURCE_DIR}/tests/data")
  set(CELFX_TEST_OUT "${CMAKE_BINARY_DIR}/test_output")
  set(dir "${PROJECT_SOURCE_DIR}/plugins/AutoShade/tests")
  celfx_add_gtest(test_autoshade_node SOURCES "${dir}/test_autoshade_effect.cpp"
                  LIBRARIES celfx_autoshade_node celfx_io)
  celfx_add_gtest(test_autoshade_cli SOURCES "${dir}/test_autoshade_cli.cpp" LIBRARIES celfx_io)
  add_dependencies(test_autoshade_cli celfx celfx_plugin_AutoShade)
endfunction()
if(CELFX_BUILD_TESTS)
  cmake_language(DEFER DIRECTORY "${PROJECT_SOURCE_DIR}" CALL celfx_autoshade_tests)
endif()
