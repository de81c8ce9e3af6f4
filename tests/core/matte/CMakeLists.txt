# SPDX-License-Identifier: Apache-2.0
# Tests of core/matte: scribble classification and GrabCut mattes.
celfx_add_gtest(test_core_matte SOURCES test_matte.cpp
  LIBRARIES celfx_matte ${OpenCV_LIBS} OpenImageIO::OpenImageIO)
target_include_directories(test_core_matte SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
