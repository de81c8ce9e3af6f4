# SPDX-License-Identifier: Apache-2.0
# core/linkage: the planar linkage of a hair lock, a serial chain or a tree
# (thesis §3.2.31-32, Fig. 3-11):
# cylinder links, joint springs, wind, soft limits, a moving base,
# Featherstone's articulated-body forward dynamics and the time stepping.
add_library(celfx_linkage STATIC
  chain.cpp
  kinematics.cpp
  forward_dynamics.cpp
  dense_dynamics.cpp
  joint_torques.cpp
  wind.cpp
  collider.cpp
  simulator.cpp
)
celfx_warnings(celfx_linkage)
celfx_module_headers(celfx_linkage core/linkage)
target_link_libraries(celfx_linkage PUBLIC celfx_image Eigen3::Eigen)
