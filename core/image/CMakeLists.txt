add_library(celfx_image STATIC image.cpp hash.cpp)
celfx_warnings(celfx_image)
target_include_directories(celfx_image PUBLIC "${PROJECT_SOURCE_DIR}")
