# Golden-image comparison: a library for tests and the celfx-idiff tool.
add_library(celfx_test_harness STATIC image_compare.cpp)
celfx_warnings(celfx_test_harness)
target_link_libraries(celfx_test_harness PUBLIC celfx_io)
celfx_module_headers(celfx_test_harness tests)  # the tests' shared helpers (tests/harness, tests/ofx, ...)

add_executable(celfx-idiff idiff_main.cpp)
celfx_warnings(celfx-idiff)
target_link_libraries(celfx-idiff PRIVATE celfx_test_harness CLI11::CLI11)

celfx_add_gtest(test_harness SOURCES test_image_compare.cpp LIBRARIES celfx_test_harness)
