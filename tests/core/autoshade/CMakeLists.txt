# SPDX-License-Identifier: Apache-2.0
celfx_add_gtest(test_core_autoshade
  SOURCES
    test_multigrid.cpp
    test_regions.cpp
    test_strokes.cpp
    test_initial_vectors.cpp
    test_inpaint.cpp
    test_surface.cpp
  LIBRARIES celfx_autoshade)
