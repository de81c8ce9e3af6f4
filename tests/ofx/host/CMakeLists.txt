# SPDX-License-Identifier: Apache-2.0
# Conformance tests of celfx_ofx_host against the C test plugins.
celfx_add_gtest(test_ofx_host
  SOURCES test_loader.cpp test_describe.cpp test_params.cpp test_render.cpp test_misbehaving.cpp
          test_suites.cpp test_planes.cpp test_strict.cpp
  LIBRARIES celfx_ofx_host)
target_compile_definitions(test_ofx_host PRIVATE
  CELFX_TEST_PLUGIN_DIR="${CELFX_TEST_PLUGIN_DIR}"
  CELFX_TEST_NOGETPLUGIN="$<TARGET_FILE:celfx_test_nogetplugin>")
add_dependencies(test_ofx_host celfx_test_CInvert celfx_test_CMisbehaving celfx_test_CPlanes celfx_test_nogetplugin)
