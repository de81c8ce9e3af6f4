# SPDX-License-Identifier: Apache-2.0
# core/shadow: the CPU core of ShadowCaster (thesis §4.2); the GPU path lives
# in gpu/ (its own target, celfx_shadow_gpu).
add_library(celfx_shadow STATIC
  geometry.cpp
  crossing_map.cpp
  shadow_on_plane.cpp
  shadow_region.cpp
  alpha_analysis.cpp
  opacity.cpp
  overhead.cpp
  image_lag.cpp
  distance_fade.cpp
  matte_blur.cpp
  contact_hardening.cpp
  shadow_caster_scene.cpp
  shadow_caster.cpp
  layers.cpp
)
celfx_warnings(celfx_shadow)
celfx_module_headers(celfx_shadow core/shadow)
target_link_libraries(celfx_shadow PUBLIC celfx_algo celfx_image)

if(CELFX_ENABLE_GPU)
  add_subdirectory(gpu)
endif()
