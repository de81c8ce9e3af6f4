# SPDX-License-Identifier: Apache-2.0
set(celfx_shadow_gpu_test_libs celfx_shadow_gpu Threads::Threads)
if(TARGET celfx_shadow)
  list(APPEND celfx_shadow_gpu_test_libs celfx_shadow)
endif()
celfx_add_gtest(test_core_shadow_gpu
  SOURCES test_light_space.cpp test_shadow_map_renderer.cpp test_gpu_vs_cpu.cpp test_timing.cpp reference_shadow.cpp
  LIBRARIES ${celfx_shadow_gpu_test_libs})
if(TARGET celfx_shadow)
  target_compile_definitions(test_core_shadow_gpu PRIVATE CELFX_HAVE_SHADOW_CPU=1)
endif()
