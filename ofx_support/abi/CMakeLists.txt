# Our declarations of the OpenFX C ABI; header-only, usable from C and C++.
add_library(celfx_ofx_abi INTERFACE)
target_include_directories(celfx_ofx_abi INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
