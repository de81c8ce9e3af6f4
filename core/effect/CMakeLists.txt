add_library(celfx_effect STATIC effect.cpp clip_frames.cpp)
celfx_warnings(celfx_effect)
celfx_module_headers(celfx_effect core/effect)
target_link_libraries(celfx_effect PUBLIC celfx_image)
