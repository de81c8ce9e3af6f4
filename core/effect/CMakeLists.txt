add_library(celfx_effect STATIC effect.cpp clip_frames.cpp)
celfx_warnings(celfx_effect)
target_link_libraries(celfx_effect PUBLIC celfx_image)
