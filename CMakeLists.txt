# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(celfx VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "OpenFX plugin suite for 2D and anime compositing")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)   # core is linked into .ofx shared objects
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CELFX_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(CELFX_BUILD_TESTS "Build the test suite" ON)
option(CELFX_ENABLE_GPU "Build the EGL/OpenGL ES paths" ON)
# A clang tree of the fuzz targets only (tests/fuzz, scripts/fuzz.sh): every
# library is built with ASan + UBSan and libFuzzer's coverage instrumentation,
# and only the libraries the targets link, so CI can afford it.
option(CELFX_FUZZ "Build only the libFuzzer targets (clang)" OFF)

# Build types: Debug, Release, RelWithDebInfo, and Sanitize (ASan + UBSan).
set(CMAKE_CXX_FLAGS_SANITIZE "-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined")
set(CMAKE_C_FLAGS_SANITIZE "${CMAKE_CXX_FLAGS_SANITIZE}")
set(CMAKE_EXE_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")
set(CMAKE_SHARED_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")
set(CMAKE_MODULE_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(CELFX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CELFX_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(CELFX_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  set(CELFX_ENABLE_GPU OFF CACHE BOOL "" FORCE)
  set(celfx_fuzz_flags "-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g")
  string(APPEND CMAKE_CXX_FLAGS " ${celfx_fuzz_flags}")
  string(APPEND CMAKE_C_FLAGS " ${celfx_fuzz_flags}")
  string(APPEND CMAKE_EXE_LINKER_FLAGS " -fsanitize=address,undefined")
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(CelfxWarnings)
include(CelfxModule)
include(CelfxPlugin)

find_package(Threads REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
# Debian 12 installs OpenColorIO's package file straight into /usr/share/cmake,
# where find_package does not look by itself.
find_package(OpenColorIO CONFIG REQUIRED HINTS /usr/share/cmake)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
if(CELFX_ENABLE_GPU)
  # EGL + OpenGL ES 3 (GLESv2 library, GLES3 headers) through pkg-config:
  # CMake 3.25's FindOpenGL has no GLES3 component.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CELFX_EGL IMPORTED_TARGET egl glesv2)
  if(NOT CELFX_EGL_FOUND)
    message(STATUS "celfx: EGL/GLES not found, GPU paths disabled")
    set(CELFX_ENABLE_GPU OFF)
  endif()
endif()

# Where bundles and the runner land inside the build tree, laid out exactly as
# they are installed, so tests run the same bundles a user installs.
set(CELFX_BUNDLE_DIR "${CMAKE_BINARY_DIR}/OFX/Plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

if(CELFX_FUZZ)
  # What the fuzz targets link, and nothing else.
  foreach(dir core/image core/io core/color core/effect ofx_support/abi ofx_support/host ofx_support/runner)
    add_subdirectory(${dir})
  endforeach()
  # HairInbetween's core, for the SVG key target (core/vector).
  foreach(dir core/algo core/linkage core/hair core/deform core/skeleton core/motion_clone core/vector)
    add_subdirectory(${dir})
  endforeach()
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(core)
add_subdirectory(ofx_support)

# Every plugins/<Name>/ with a CMakeLists.txt is a node: adding one touches
# only its own folder.
file(GLOB celfx_plugin_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/plugins/*")
list(SORT celfx_plugin_dirs)
foreach(dir IN LISTS celfx_plugin_dirs)
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()
include(CelfxPackage)

add_subdirectory(bench)

if(CELFX_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
