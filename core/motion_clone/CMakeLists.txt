# SPDX-License-Identifier: Apache-2.0
# core/motion_clone: HairInbetween's reference mode (thesis §3.1): joint
# angles measured on a reference sequence, torques per joint and frame
# (eqs. 3.5-3.7), control points (§3.1.32), re-application to another lock
# (eqs. 3-8, 3-9, RK4 of eq. 3.4), the torque track file, and the reference
# locks followed through a sequence and cloned onto a key (reference_locks).
add_library(celfx_motion_clone STATIC
  reference_angles.cpp
  torque_track.cpp
  control_points.cpp
  clone_motion.cpp
  json_reader.cpp
  torque_file.cpp
  reference_locks.cpp
  plan_cache.cpp
  track_set.cpp
)
celfx_warnings(celfx_motion_clone)
celfx_module_headers(celfx_motion_clone core/motion_clone)
target_link_libraries(celfx_motion_clone PUBLIC celfx_hair celfx_linkage celfx_skeleton celfx_files Eigen3::Eigen)
