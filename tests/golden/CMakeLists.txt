# Golden-image cases: every plugins/<Node>/cases/<case>/case.json becomes one
# CTest test `golden.<Node>.<case>`, run through the real celfx and bundles.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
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
    list(APPEND update_commands COMMAND ${cmd} --update)
  endforeach()
endforeach()

# The one documented way to regenerate references: `cmake --build build
# --target update-goldens`, then review the images and say why in the commit.
add_custom_target(update-goldens ${update_commands}
  DEPENDS celfx celfx-idiff ${plugin_targets}
  COMMENT "Regenerating golden references (review them before committing)")
