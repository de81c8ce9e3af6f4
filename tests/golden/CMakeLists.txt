# Golden-image cases: every plugins/<Node>/cases/<case>/case.json becomes
# three CTest tests, all through the real bundles:
#   golden.<Node>.<case>         celfx, compared with the case's ref/
#   golden_strict.<Node>.<case>  the same in the host's strict mode, same ref/
#   natron.<Node>.<case>         a real Natron 2.5 against celfx on the same
#                                inputs; skipped (not passed) where Natron is
#                                absent, as in a user's clone
# Debian's own interpreter first: the case checks (checks.py) use Debian's
# python3-openimageio and python3-numpy, which another Python on PATH (a
# pyenv shim, say) does not see.
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(CELFX_NATRON_DIR "${PROJECT_SOURCE_DIR}/../shared/hosts/natron" CACHE PATH
    "Folder of natron-render (a headless Natron 2.5) for the natron.* tests")
# Sanitized bundles cannot load into an uninstrumented Natron (the ASan
# runtime must come first in the process): there the natron.* tests skip.
set(natron_dir "${CELFX_NATRON_DIR}")
if(CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  set(natron_dir "sanitized-build")
endif()
get_property(plugin_dirs GLOBAL PROPERTY CELFX_PLUGIN_DIRS)
get_property(plugin_targets GLOBAL PROPERTY CELFX_PLUGIN_TARGETS)
set(update_commands "")
foreach(dir IN LISTS plugin_dirs)
  get_filename_component(node "${dir}" NAME)
  file(GLOB cases LIST_DIRECTORIES true CONFIGURE_DEPENDS "${dir}/cases/*")
  foreach(case_dir IN LISTS cases)
    if(NOT EXISTS "${case_dir}/case.json")
      continue()
    endif()
    get_filename_component(case "${case_dir}" NAME)
    set(cmd "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/run_golden.py"
        --celfx "$<TARGET_FILE:celfx>" --idiff "$<TARGET_FILE:celfx-idiff>"
        --case "${case_dir}" --data "${CELFX_TEST_DATA}"
        --out "${CELFX_TEST_OUT}/golden/${node}/${case}" --plugin-path "${CELFX_BUNDLE_DIR}")
    add_test(NAME golden.${node}.${case} COMMAND ${cmd})
    set_tests_properties(golden.${node}.${case} PROPERTIES SKIP_RETURN_CODE 77)
    add_test(NAME golden_strict.${node}.${case} COMMAND ${cmd} --host strict
             --out "${CELFX_TEST_OUT}/golden_strict/${node}/${case}")
    set_tests_properties(golden_strict.${node}.${case} PROPERTIES SKIP_RETURN_CODE 77)
    add_test(NAME natron.${node}.${case} COMMAND ${cmd} --host natron --natron "${natron_dir}"
             --out "${CELFX_TEST_OUT}/natron/${node}/${case}")
    # One Natron at a time: NatronRenderer instances started together on a
    # fresh machine race on first-run caches (seen as a Read that reads nothing).
    set_tests_properties(natron.${node}.${case} PROPERTIES SKIP_RETURN_CODE 77 RESOURCE_LOCK natron)
    list(APPEND update_commands COMMAND ${cmd} --update)
  endforeach()
endforeach()

# The one documented way to regenerate references: `cmake --build build
# --target update-goldens`, then review the images and say why in the commit.
add_custom_target(update-goldens ${update_commands}
  DEPENDS celfx celfx-idiff ${plugin_targets}
  COMMENT "Regenerating golden references (review them before committing)")

# The harness's own rules (test_harness.py): checks before --update writes,
# no case without a check, helpers raise on an empty mask, Natron's abort and
# compare count. ~20 s (one Blur case, and one tiny Natron render where Natron
# is present).
add_test(NAME golden_harness
         COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_harness.py"
                 --celfx "$<TARGET_FILE:celfx>" --idiff "$<TARGET_FILE:celfx-idiff>"
                 --plugin-path "${CELFX_BUNDLE_DIR}" --data "${CELFX_TEST_DATA}" --natron "${natron_dir}"
                 --out "${CELFX_TEST_OUT}/golden_harness")
set_tests_properties(golden_harness PROPERTIES RESOURCE_LOCK natron)
