# SPDX-License-Identifier: Apache-2.0
# Owned by the matte module: scribble-based object matting (GrabCut + refinement).
add_library(celfx_matte STATIC matte.cpp)
celfx_warnings(celfx_matte)
celfx_module_headers(celfx_matte core/matte)
target_link_libraries(celfx_matte PUBLIC celfx_image PRIVATE ${OpenCV_LIBS})
target_include_directories(celfx_matte SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
