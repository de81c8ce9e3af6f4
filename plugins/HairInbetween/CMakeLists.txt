# SPDX-License-Identifier: Apache-2.0
# HairInbetween: simulation-based in-betweens of hand-drawn hair locks
# (thesis 3.2, 5.2). The glue (hair_glue.cpp) turns key drawings into locks,
# skeletons, simulated intervals (core/hair) and ARAP-warped pixels
# (core/deform); clone_glue.cpp is the Clone motion mode (thesis 3.1:
# torques measured on a reference sequence, core/motion_clone);
# svg_keys.cpp reads vector keys (pugixml lists the locks, librsvg + cairo
# render them); the node (hair_inbetween_node.cpp) talks to the host. Without librsvg/cairo the node builds and keySVG fails clearly.
find_package(PkgConfig)
find_package(pugixml REQUIRED)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(CELFX_RSVG IMPORTED_TARGET librsvg-2.0 cairo)
endif()
add_library(celfx_hair_inbetween STATIC schema.cpp hair_glue.cpp clone_glue.cpp svg_keys.cpp)
celfx_warnings(celfx_hair_inbetween)
set_target_properties(celfx_hair_inbetween PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(celfx_hair_inbetween PUBLIC celfx_effect celfx_hair celfx_deform celfx_skeleton celfx_motion_clone
                      PRIVATE pugixml::pugixml)
if(CELFX_RSVG_FOUND)
  target_link_libraries(celfx_hair_inbetween PRIVATE PkgConfig::CELFX_RSVG)
  target_compile_definitions(celfx_hair_inbetween PRIVATE CELFX_HAIR_SVG=1)
else()
  message(STATUS "HairInbetween: librsvg-2.0 / cairo not found: SVG keys (keySVG) disabled")
endif()
# The fuzz tree (CELFX_FUZZ) needs only the library, for its SVG key target.
if(NOT CELFX_FUZZ)
  celfx_add_plugin(HairInbetween SOURCES hair_inbetween_node.cpp LIBRARIES celfx_hair_inbetween)
endif()
