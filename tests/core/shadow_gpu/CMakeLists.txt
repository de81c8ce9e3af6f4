# SPDX-License-Identifier: Apache-2.0
celfx_add_gtest(test_core_shadow_gpu
  SOURCES test_light_space.cpp test_shadow_map_renderer.cpp test_gpu_vs_cpu.cpp test_timing.cpp test_lifetime.cpp reference_shadow.cpp
  LIBRARIES celfx_shadow_gpu celfx_shadow Threads::Threads)
# The GPU path is compared with the CPU path once celfx_shadow builds it.
get_target_property(celfx_shadow_sources celfx_shadow SOURCES)
if(celfx_shadow_sources MATCHES "shadow_on_plane")
  target_compile_definitions(test_core_shadow_gpu PRIVATE CELFX_HAVE_SHADOW_CPU=1)
endif()
