# SPDX-License-Identifier: Apache-2.0
# core/vector: HairInbetween's vector files: SVG keys read into locks
# (pugixml lists the locks, librsvg + cairo render them) and lock contours
# written as SVG and JSON. Without librsvg/cairo it builds and SVG keys fail
# clearly.
find_package(PkgConfig)
find_package(pugixml REQUIRED)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(CELFX_RSVG IMPORTED_TARGET librsvg-2.0 cairo)
endif()
add_library(celfx_vector STATIC svg_keys.cpp contours.cpp)
celfx_warnings(celfx_vector)
celfx_module_headers(celfx_vector core/vector)
target_link_libraries(celfx_vector PUBLIC celfx_hair PRIVATE pugixml::pugixml)
if(CELFX_RSVG_FOUND)
  target_link_libraries(celfx_vector PRIVATE PkgConfig::CELFX_RSVG)
  target_compile_definitions(celfx_vector PRIVATE CELFX_HAIR_SVG=1)
else()
  message(STATUS "core/vector: librsvg-2.0 / cairo not found: SVG keys (keySVG) disabled")
endif()
