# SPDX-License-Identifier: Apache-2.0
set(shadow_caster_libs celfx_shadow celfx_matte)
if(TARGET celfx_shadow_gpu)
  list(APPEND shadow_caster_libs celfx_shadow_gpu)
endif()
celfx_add_plugin(ShadowCaster SOURCES schema.cpp shadow_caster_node.cpp LIBRARIES ${shadow_caster_libs})
if(TARGET celfx_shadow_gpu)
  target_compile_definitions(celfx_plugin_ShadowCaster PRIVATE CELFX_SHADOW_GPU=1)
endif()
