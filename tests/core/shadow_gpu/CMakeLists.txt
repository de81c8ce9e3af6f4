# SPDX-License-Identifier: Apache-2.0
if(NOT CELFX_ENABLE_GPU)
  return()
endif()
celfx_add_gtest(test_core_shadow_gpu
  SOURCES test_light_space.cpp test_shadow_map_renderer.cpp test_gpu_vs_cpu.cpp test_golden_inputs.cpp
          test_timing.cpp test_lifetime.cpp reference_shadow.cpp
  LIBRARIES celfx_shadow_gpu celfx_shadow celfx_io Threads::Threads)
