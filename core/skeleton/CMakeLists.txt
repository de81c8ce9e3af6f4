# SPDX-License-Identifier: Apache-2.0
# core/skeleton: skeletons of hair locks (thesis §3.2.21): DCE, EDT,
# skeleton growing, DSE pruning, trunk and joints, a forked lock's tree of
# joints. Used by HairInbetween and by AutoShade's hair strokes (§4.1.5).
add_library(celfx_skeleton STATIC
  polyline.cpp
  dce.cpp
  mask_grid.cpp
  distance_transform.cpp
  skeleton_growing.cpp
  skeleton_graph.cpp
  dse.cpp
  skeleton.cpp
  lock_tree.cpp
)
celfx_warnings(celfx_skeleton)
celfx_module_headers(celfx_skeleton core/skeleton)
target_link_libraries(celfx_skeleton PUBLIC celfx_image Eigen3::Eigen PRIVATE ${OpenCV_LIBS})
target_include_directories(celfx_skeleton SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
