# Owned by the io module. Sources: layers, EXR/PNG read and write, EXR header
# checks, sequences, temporary files renamed into place.
add_library(celfx_io STATIC layers.cpp exr_io.cpp exr_header.cpp sequence.cpp temp_file.cpp validate.cpp)
celfx_warnings(celfx_io)
target_link_libraries(celfx_io PUBLIC celfx_image OpenImageIO::OpenImageIO)
if(TARGET Imath::Imath)
  target_link_libraries(celfx_io PRIVATE Imath::Imath)
endif()
