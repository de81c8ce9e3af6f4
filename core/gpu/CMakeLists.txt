# SPDX-License-Identifier: Apache-2.0
# core/gpu: the headless EGL context the GPU paths share.
if(NOT CELFX_ENABLE_GPU)
  return()
endif()
add_library(celfx_gpu STATIC egl_context.cpp)
celfx_warnings(celfx_gpu)
celfx_module_headers(celfx_gpu core/gpu)
target_link_libraries(celfx_gpu PUBLIC celfx_image PkgConfig::CELFX_EGL)
