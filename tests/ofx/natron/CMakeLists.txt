# SPDX-License-Identifier: Apache-2.0
# Multi-plane in a real Natron (natron_planes.py); skipped (77) without it.
set(CELFX_NATRON_DIR "${PROJECT_SOURCE_DIR}/../shared/hosts/natron" CACHE PATH
    "Folder of natron-render (a headless Natron 2.5) for the natron.* tests")
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT TARGET celfx OR NOT TARGET celfx_test_bundle_adapter OR NOT Python3_FOUND)
  return()
endif()
# Sanitized bundles cannot load into an uninstrumented Natron (the ASan
# runtime must come first in the process): there these tests skip.
set(natron_dir "${CELFX_NATRON_DIR}")
if(CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  set(natron_dir "sanitized-build")
endif()
foreach(check shadow read-layer)
  add_test(NAME natron_planes.${check}
           COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/natron_planes.py" ${check}
                   --natron "${natron_dir}" --celfx "$<TARGET_FILE:celfx>" --idiff "$<TARGET_FILE:celfx-idiff>"
                   --plugin-path "${CELFX_BUNDLE_DIR}"
                   --test-bundle "${CELFX_TEST_PLUGIN_DIR}/CelfxAdapterTest.ofx.bundle"
                   --data "${CELFX_TEST_DATA}" --out "${CELFX_TEST_OUT}/natron_planes/${check}")
  # One Natron at a time, as the natron.* golden tests (tests/golden).
  set_tests_properties(natron_planes.${check} PROPERTIES SKIP_RETURN_CODE 77 RESOURCE_LOCK natron)
endforeach()
