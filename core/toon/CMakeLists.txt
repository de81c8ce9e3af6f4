# SPDX-License-Identifier: Apache-2.0
# core/toon: toon shading from surface normals (thesis §4.1.4), used by AutoShade.
add_library(celfx_toon STATIC toon.cpp)
celfx_warnings(celfx_toon)
celfx_module_headers(celfx_toon core/toon)
target_link_libraries(celfx_toon PUBLIC celfx_algo celfx_image)
