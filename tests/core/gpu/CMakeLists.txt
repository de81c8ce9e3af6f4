if(NOT CELFX_ENABLE_GPU)
  return()
endif()
celfx_add_gtest(test_core_gpu SOURCES test_egl_context.cpp LIBRARIES celfx_gpu)
