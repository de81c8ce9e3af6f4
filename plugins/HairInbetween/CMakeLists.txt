# SPDX-License-Identifier: Apache-2.0
# HairInbetween: simulation-based in-betweens of hand-drawn hair locks
# (thesis 3.2, 5.2). The algorithm is core's: core/hair (locks, roots, one
# interval end to end), core/deform (ARAP, the warp), core/motion_clone (the
# Clone motion mode, thesis 3.1), core/vector (SVG keys, contour export).
# Here: the schema, the keys as the render fetches them (key_input) and the
# node (hair_inbetween_node.cpp), which talks to the host.
add_library(celfx_hair_inbetween STATIC schema.cpp key_input.cpp)
celfx_warnings(celfx_hair_inbetween)
celfx_module_headers(celfx_hair_inbetween plugins/HairInbetween)
set_target_properties(celfx_hair_inbetween PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(celfx_hair_inbetween PUBLIC celfx_effect celfx_hair celfx_deform celfx_skeleton celfx_motion_clone
                      celfx_vector)
# celfx_ofx_abi: the schema declares celfx's shared-work parameters (celfx_ofx/celfx_protocol.h).
target_link_libraries(celfx_hair_inbetween PRIVATE celfx_ofx_abi)
celfx_add_plugin(HairInbetween SOURCES hair_inbetween_node.cpp LIBRARIES celfx_hair_inbetween)
