# Farm rendering: `celfx job` bundles checked and run by Open Job
# Description's own CLI, and celfx's resumable, stoppable renders.
# openjd comes from the venv scripts/install-deps.sh makes; the tests that
# need it skip themselves when it is not found.
find_program(CELFX_OPENJD NAMES openjd HINTS "${PROJECT_SOURCE_DIR}/.venv-openjd/bin"
             DOC "Open Job Description CLI (openjd) for the farm tests")
if(NOT CELFX_OPENJD)
  message(STATUS "openjd not found (run scripts/install-deps.sh): the farm tests that run it will be skipped")
endif()
celfx_add_gtest(test_farm SOURCES test_farm.cpp LIBRARIES celfx_runner celfx_io)
add_dependencies(test_farm celfx)
get_property(plugin_targets GLOBAL PROPERTY CELFX_PLUGIN_TARGETS)
if(plugin_targets)
  add_dependencies(test_farm ${plugin_targets})
endif()
set(openjd_path "${CELFX_OPENJD}")
if(NOT CELFX_OPENJD)
  set(openjd_path "")
endif()
target_compile_definitions(test_farm PRIVATE CELFX_OPENJD="${openjd_path}")
