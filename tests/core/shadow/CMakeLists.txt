# SPDX-License-Identifier: Apache-2.0
celfx_add_gtest(test_core_shadow
  SOURCES
    test_geometry.cpp
  LIBRARIES celfx_shadow)
