# SPDX-License-Identifier: Apache-2.0
# The layering is the build's (cmake/CelfxModule.cmake): checked on the
# compile commands this tree really uses.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME layering.IncludesAreWhatTargetsLink
         COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py"
                 --build "${CMAKE_BINARY_DIR}" --source "${PROJECT_SOURCE_DIR}")
