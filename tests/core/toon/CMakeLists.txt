# SPDX-License-Identifier: Apache-2.0
celfx_add_gtest(test_core_toon SOURCES test_toon.cpp LIBRARIES celfx_toon)
