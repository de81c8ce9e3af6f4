# SPDX-License-Identifier: Apache-2.0
# GPU path of ShadowCaster: a shadow map through headless EGL + OpenGL ES 3.
# Data (light_space), GLSL (shaders.h) and glue (shadow_map_renderer) apart,
# in the manner of OpenColorIO's ops; checked against the CPU path in
# tests/core/shadow_gpu.
add_library(celfx_shadow_gpu STATIC light_space.cpp gl_program.cpp shadow_map_renderer.cpp)
celfx_warnings(celfx_shadow_gpu)
celfx_module_headers(celfx_shadow_gpu core/shadow/gpu)
# celfx_shadow: the scene geometry shared with the CPU path (one model).
target_link_libraries(celfx_shadow_gpu PUBLIC celfx_shadow celfx_gpu celfx_image)
