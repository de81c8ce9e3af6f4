# Owned by the color module.
add_library(celfx_color STATIC color.cpp)
celfx_warnings(celfx_color)
target_link_libraries(celfx_color PUBLIC celfx_image OpenColorIO::OpenColorIO)
target_compile_definitions(celfx_color PRIVATE
  CELFX_SOURCE_OCIO_CONFIG="${PROJECT_SOURCE_DIR}/share/ocio/config.ocio")
