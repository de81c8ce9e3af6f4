# SPDX-License-Identifier: Apache-2.0
# Every celfx bundle of the build through our host (found at test time).
celfx_add_gtest(test_ofx_bundles SOURCES test_concurrent_actions.cpp LIBRARIES celfx_ofx_host)
get_property(plugin_targets GLOBAL PROPERTY CELFX_PLUGIN_TARGETS)
if(plugin_targets)
  add_dependencies(test_ofx_bundles ${plugin_targets})
endif()
