# SPDX-License-Identifier: Apache-2.0
celfx_add_gtest(test_core_shadow
  SOURCES
    test_geometry.cpp
    test_shadow_on_plane.cpp
    test_shadow_region.cpp
  LIBRARIES celfx_shadow)
