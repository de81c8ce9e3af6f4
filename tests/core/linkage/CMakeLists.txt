# SPDX-License-Identifier: Apache-2.0
celfx_add_gtest(test_core_linkage
  SOURCES
    test_dynamics.cpp
    test_simulator.cpp
    test_tree.cpp
    test_tree_simulator.cpp
  LIBRARIES celfx_linkage)
