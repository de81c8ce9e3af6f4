# SPDX-License-Identifier: Apache-2.0
celfx_add_gtest(test_core_skeleton
  SOURCES
    test_dce.cpp
    test_distance_transform.cpp
    test_skeleton.cpp
    test_lock_tree.cpp
  LIBRARIES celfx_skeleton celfx_linkage)
