# SPDX-License-Identifier: Apache-2.0
# Test tree mirrors the source tree. Shared small inputs live in tests/data.
set(CELFX_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(CELFX_TEST_OUT "${CMAKE_BINARY_DIR}/test_output")
file(MAKE_DIRECTORY "${CELFX_TEST_OUT}")

# celfx_add_gtest(<name> SOURCES ... LIBRARIES ...): one gtest executable,
# its cases registered with CTest one by one.
function(celfx_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  celfx_warnings(${name})
  celfx_module_headers(${name} tests)
  target_link_libraries(${name} PRIVATE ${T_LIBRARIES} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    CELFX_TEST_DATA="${CELFX_TEST_DATA}" CELFX_TEST_OUT="${CELFX_TEST_OUT}"
    CELFX_BUNDLE_DIR="${CELFX_BUNDLE_DIR}" CELFX_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OCIO=")
endfunction()

# Every tests/core/<module>/ mirrors core/<module>/; GPU modules skip
# themselves when the GPU paths are off. The OFX, harness, golden and runner
# trees come after the core ones, then the farm tests and the fuzz targets'
# regression runs.
file(GLOB celfx_core_test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/core/*")
list(SORT celfx_core_test_dirs)
foreach(dir IN LISTS celfx_core_test_dirs ITEMS ofx harness golden runner farm fuzz package layering)
  if(NOT IS_ABSOLUTE "${dir}")
    set(dir "${CMAKE_CURRENT_SOURCE_DIR}/${dir}")
  endif()
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()

# A node's own tests live beside it, in plugins/<Name>/tests/ (found, not
# listed: adding a node touches only its folder).
file(GLOB celfx_plugin_test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/plugins/*/tests")
list(SORT celfx_plugin_test_dirs)
foreach(dir IN LISTS celfx_plugin_test_dirs)
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
    get_filename_component(node_dir "${dir}" DIRECTORY)
    get_filename_component(node "${node_dir}" NAME)
    add_subdirectory("${dir}" "${CMAKE_CURRENT_BINARY_DIR}/plugins/${node}")
  endif()
endforeach()
