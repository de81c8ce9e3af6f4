# SPDX-License-Identifier: Apache-2.0
celfx_add_gtest(test_core_motion_clone
  SOURCES
    test_reference_angles.cpp
    test_torque_track.cpp
    test_control_points.cpp
    test_clone_motion.cpp
    test_torque_file.cpp
    test_plan_cache.cpp
  LIBRARIES celfx_motion_clone)
