# SPDX-License-Identifier: Apache-2.0
# core/autoshade: the geometry of AutoShade (thesis §4.1.2-4.1.3, 4.1.5):
# regions and strokes from flats and line art, initial vectors, dense vectors
# by inpainting (eqs. 4.1, 4.2), and the surface (height, normals). Toon
# shading itself lives in core/toon.
add_library(celfx_autoshade STATIC
  colour_wheel.cpp
  regions.cpp
  strokes.cpp
  hair_strokes.cpp
  initial_vectors.cpp
  multigrid.cpp
  surface.cpp
  inpaint.cpp
  autoshade.cpp
)
celfx_warnings(celfx_autoshade)
celfx_module_headers(celfx_autoshade core/autoshade)
target_link_libraries(celfx_autoshade PUBLIC celfx_algo celfx_image PRIVATE celfx_skeleton)
