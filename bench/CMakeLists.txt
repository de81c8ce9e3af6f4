# Benchmarks run on demand, never as tests: `cmake --build build --target bench`.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_custom_target(bench
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/passthrough.py" --celfx "$<TARGET_FILE:celfx>"
    DEPENDS celfx USES_TERMINAL COMMENT "celfx passthrough against oiiotool")
endif()
