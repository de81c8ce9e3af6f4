# SPDX-License-Identifier: Apache-2.0
# Third-party-style OFX plugins in plain C99, built into bundles in a
# test-only plugin folder (never installed):
#   ${CELFX_TEST_PLUGIN_DIR}/CInvert.ofx.bundle       org.celfx.test.CInvert
#   ${CELFX_TEST_PLUGIN_DIR}/CMisbehaving.ofx.bundle  org.celfx.test.Misbehaving & co
#   ${CELFX_TEST_PLUGIN_DIR}/CPlanes.ofx.bundle       org.celfx.test.CPlanes (multi-plane suite)
# and, outside that folder, a binary without OfxGetPlugin that the host tests
# copy into a broken bundle.
function(celfx_c_test_module target output_dir output_name)
  add_library(${target} MODULE ${ARGN})
  set_target_properties(${target} PROPERTIES
    PREFIX "" OUTPUT_NAME "${output_name}" SUFFIX ".ofx"
    LIBRARY_OUTPUT_DIRECTORY "${output_dir}"
    C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
    C_VISIBILITY_PRESET hidden)
  # C flags here, not celfx_warnings (its C++-only flags do not apply).
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(CELFX_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  target_link_libraries(${target} PRIVATE celfx_ofx_abi m)
endfunction()

function(celfx_c_test_bundle name)
  set(bundle "${CELFX_TEST_PLUGIN_DIR}/${name}.ofx.bundle")
  celfx_c_test_module(celfx_test_${name} "${bundle}/Contents/Linux-x86-64" "${name}" ${ARGN})
  set(CELFX_TEST_BUNDLE_NAME "${name}")
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Info.plist.in" "${bundle}/Contents/Info.plist" @ONLY)
endfunction()

celfx_c_test_bundle(CInvert cinvert.c)
celfx_c_test_bundle(CMisbehaving misbehaving.c)
celfx_c_test_bundle(CPlanes cplanes.c)
celfx_c_test_module(celfx_test_nogetplugin "${CMAKE_CURRENT_BINARY_DIR}/broken" NoGetPlugin nogetplugin.c)
