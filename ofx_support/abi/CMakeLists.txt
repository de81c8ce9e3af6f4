# Our declarations of the OpenFX C ABI; header-only, usable from C and C++.
add_library(celfx_ofx_abi INTERFACE)
target_include_directories(celfx_ofx_abi INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
# Natron's plane strings, shared by the adapter and the host.
celfx_module_headers(celfx_ofx_abi ofx_support/planes.h)

# The release version, the one in project() and nowhere else: what every
# bundle reports (kOfxPropVersion, kOfxPropVersionLabel), what the host says it
# is, and what `celfx --version` prints.
add_library(celfx_version INTERFACE)
target_compile_definitions(celfx_version INTERFACE
  CELFX_VERSION_MAJOR=${PROJECT_VERSION_MAJOR} CELFX_VERSION_MINOR=${PROJECT_VERSION_MINOR}
  CELFX_VERSION_PATCH=${PROJECT_VERSION_PATCH} CELFX_VERSION="${PROJECT_VERSION}")
