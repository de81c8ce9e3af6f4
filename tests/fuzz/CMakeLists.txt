# SPDX-License-Identifier: Apache-2.0
# Fuzz targets (README, Development): one tests/fuzz/fuzz_<name>.cpp per entry
# point, each exposing LLVMFuzzerTestOneInput.
#  * clang tree configured with -DCELFX_FUZZ=ON (scripts/fuzz.sh): fuzz_<name>
#    linked with libFuzzer + ASan + UBSan, for fuzzing campaigns.
#  * every other tree (gcc Release, Sanitize): fuzz_<name>_replay, the target
#    with our standalone driver (standalone_main.cpp).
# Either way ctest runs fuzz_regress.<name>: the target over its seed corpus
# (corpus/<name>/) and every input a campaign found (regress/<name>/), so a
# fixed crash stays fixed in both CI builds.
set(celfx_fuzz_dir "${CMAKE_CURRENT_SOURCE_DIR}")

add_library(celfx_fuzz_support STATIC fuzz_support.cpp)
celfx_warnings(celfx_fuzz_support)

function(celfx_add_fuzz_target name)
  cmake_parse_arguments(F "" "" "LIBRARIES" ${ARGN})
  set(corpus "${celfx_fuzz_dir}/corpus/${name}")
  set(regress "${celfx_fuzz_dir}/regress/${name}")
  if(NOT IS_DIRECTORY "${regress}")
    set(regress "")  # nothing found yet
  endif()
  if(CELFX_FUZZ)
    set(exe fuzz_${name})
    add_executable(${exe} fuzz_${name}.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    # -runs=0: run the files given, fuzz nothing.
    add_test(NAME fuzz_regress.${name} COMMAND ${exe} -runs=0 ${corpus} ${regress})
  else()
    set(exe fuzz_${name}_replay)
    add_executable(${exe} fuzz_${name}.cpp standalone_main.cpp)
    add_test(NAME fuzz_regress.${name} COMMAND ${exe} ${corpus} ${regress})
  endif()
  celfx_warnings(${exe})
  target_include_directories(${exe} PRIVATE "${celfx_fuzz_dir}")
  target_link_libraries(${exe} PRIVATE celfx_fuzz_support ${F_LIBRARIES})
  # Sanitizer options as scripts/fuzz.sh sets them: leaks are reported with
  # full stacks so that lsan.supp matches the frames of libraries built
  # without frame pointers (OpenImageIO, libpng, librsvg).
  set_tests_properties(fuzz_regress.${name} PROPERTIES LABELS fuzz ENVIRONMENT
    "OCIO=;ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endfunction()

celfx_add_fuzz_target(frame_pattern LIBRARIES celfx_io)
celfx_add_fuzz_target(layer_names LIBRARIES celfx_io)
celfx_add_fuzz_target(param_text LIBRARIES celfx_runner)
celfx_add_fuzz_target(command_line LIBRARIES celfx_runner)
celfx_add_fuzz_target(image_read LIBRARIES celfx_io)
celfx_add_fuzz_target(ofx_suites LIBRARIES celfx_ofx_host)
# HairInbetween's SVG keys (core/vector).
if(TARGET celfx_vector)
  celfx_add_fuzz_target(svg_keys LIBRARIES celfx_vector)
endif()
# HairInbetween's simulation cache files (core/hair).
if(TARGET celfx_hair)
  celfx_add_fuzz_target(interval_file LIBRARIES celfx_hair)
endif()
# HairInbetween's torque track files (core/motion_clone).
if(TARGET celfx_motion_clone)
  celfx_add_fuzz_target(torque_file LIBRARIES celfx_motion_clone)
endif()
