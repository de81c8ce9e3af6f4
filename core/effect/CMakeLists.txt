add_library(celfx_effect STATIC effect.cpp)
celfx_warnings(celfx_effect)
target_link_libraries(celfx_effect PUBLIC celfx_image)
