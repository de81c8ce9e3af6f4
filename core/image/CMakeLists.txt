add_library(celfx_image STATIC image.cpp hash.cpp)
celfx_warnings(celfx_image)
# core/status.h (Status, Error) is the whole core's: it comes with the image module, which every module links.
celfx_module_headers(celfx_image core/image core/status.h)
