add_library(celfx_gpu STATIC egl_context.cpp)
celfx_warnings(celfx_gpu)
target_link_libraries(celfx_gpu PUBLIC celfx_image PkgConfig::CELFX_EGL)
