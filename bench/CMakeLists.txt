# Benchmarks run on demand, never as tests: `cmake --build build --target bench`.
# Each bench binary's `--smoke` runs every case once on a tiny input and
# checks the results, no timing: a ctest bench_smoke.<name> (seconds), so
# those binaries are built with the tree.
if(CELFX_BUILD_TESTS)
  enable_testing()
endif()
if(TARGET celfx_shadow)
  add_executable(shadow_caster_bench shadow_caster_bench.cpp)
  celfx_warnings(shadow_caster_bench)
  target_link_libraries(shadow_caster_bench PRIVATE celfx_shadow ${OpenCV_LIBS})
  if(CELFX_BUILD_TESTS)
    add_test(NAME bench_smoke.shadow_caster_bench COMMAND shadow_caster_bench --smoke)
  endif()
endif()
# Benchmarks built with everything and run once each on a tiny input by
# CTest (bench_smoke.<name>: `<bench> --smoke`, every case once, no timing
# asserted, a failed timed call fails), so none silently stops compiling or
# times a failure. ~10 s for both below.
if(CELFX_BUILD_TESTS)
  enable_testing()
endif()
function(celfx_bench_smoke target)
  if(CELFX_BUILD_TESTS)
    add_test(NAME bench_smoke.${target} COMMAND ${target} --smoke)
  endif()
endfunction()
if(TARGET celfx_autoshade)
  add_executable(autoshade_bench autoshade_bench.cpp)
  celfx_warnings(autoshade_bench)
  target_link_libraries(autoshade_bench PRIVATE celfx_autoshade Eigen3::Eigen OpenImageIO::OpenImageIO)
  # The Morevna head of the repository's test data by default (no path
  # outside the repository).
  target_compile_definitions(autoshade_bench PRIVATE CELFX_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  celfx_bench_smoke(autoshade_bench)
endif()
if(TARGET celfx_hair AND TARGET celfx_deform)
  # HairInbetween core: ABA vs dense dynamics, ARAP, a whole interval.
  add_executable(hair_bench hair_bench.cpp)
  celfx_warnings(hair_bench)
  target_link_libraries(hair_bench PRIVATE celfx_hair celfx_deform)
  celfx_bench_smoke(hair_bench)
endif()
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_custom_target(bench
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/passthrough.py" --celfx "$<TARGET_FILE:celfx>"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/frame_phases.py" --celfx "$<TARGET_FILE:celfx>"
            --plugin-path "${CELFX_BUNDLE_DIR}"
    COMMAND "$<TARGET_FILE:shadow_caster_bench>"
    DEPENDS celfx shadow_caster_bench USES_TERMINAL COMMENT "celfx benchmarks")
endif()
