# SPDX-License-Identifier: Apache-2.0
celfx_add_gtest(test_core_deform
  SOURCES
    test_lock_mesh.cpp
    test_arap.cpp
  LIBRARIES celfx_deform)
