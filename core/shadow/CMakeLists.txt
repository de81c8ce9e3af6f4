# SPDX-License-Identifier: Apache-2.0
# core/shadow: the CPU core of ShadowCaster (thesis §4.2); the GPU path lives
# in gpu/ (its own target).
add_library(celfx_shadow STATIC
  geometry.cpp
  crossing_map.cpp
)
celfx_warnings(celfx_shadow)
target_link_libraries(celfx_shadow PUBLIC celfx_algo celfx_image)
