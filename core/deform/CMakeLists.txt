# SPDX-License-Identifier: Apache-2.0
# core/deform: a hair lock's shape carried by its joints (thesis §3.2.22):
# the lock's Delaunay mesh and its as-rigid-as-possible deformation.
add_library(celfx_deform STATIC
  lock_mesh.cpp
  arap.cpp
  warp.cpp
)
celfx_warnings(celfx_deform)
celfx_module_headers(celfx_deform core/deform)
target_link_libraries(celfx_deform PUBLIC celfx_image Eigen3::Eigen PRIVATE ${OpenCV_LIBS})
target_include_directories(celfx_deform SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
