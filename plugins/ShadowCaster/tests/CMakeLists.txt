# SPDX-License-Identifier: Apache-2.0
# ShadowCaster's node-level tests beside its golden cases (cases/): the
# bundle driven through our host.
celfx_add_gtest(test_shadow_caster_node SOURCES test_shadow_caster_memory.cpp test_shadow_caster_schema.cpp LIBRARIES celfx_ofx_host)
add_dependencies(test_shadow_caster_node celfx_plugin_ShadowCaster)
