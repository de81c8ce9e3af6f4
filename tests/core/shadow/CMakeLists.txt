# SPDX-License-Identifier: Apache-2.0
celfx_add_gtest(test_core_shadow
  SOURCES
    test_geometry.cpp
    test_shadow_on_plane.cpp
    test_shadow_region.cpp
    test_alpha_analysis.cpp
    test_overhead.cpp
    test_image_lag.cpp
    test_softness.cpp
    test_shadow_caster.cpp
    test_region_bound.cpp
    test_memory.cpp
  LIBRARIES celfx_shadow celfx_io)
