# Owned by the io module. Sources: layers, EXR/PNG read and write, EXR header
# checks, sequences, temporary files renamed into place.
# celfx_files: the part with no OpenImageIO (frame-number patterns and paths,
# JSON string text, files written through a temporary renamed into place), for the modules that
# write their own files (core/hair's simulation cache, core/motion_clone's
# torque tracks, core/vector's contours) without linking an image library.
add_library(celfx_files STATIC sequence.cpp temp_file.cpp json_text.cpp number_text.cpp)
celfx_warnings(celfx_files)
celfx_module_headers(celfx_files core/io)  # celfx_io links it: one folder, two targets
target_link_libraries(celfx_files PUBLIC celfx_image)
add_library(celfx_io STATIC layers.cpp exr_read.cpp exr_write.cpp exr_attributes.cpp half_convert.cpp exr_header.cpp validate.cpp)
celfx_warnings(celfx_io)
target_link_libraries(celfx_io PUBLIC celfx_files celfx_image OpenImageIO::OpenImageIO)
if(TARGET Imath::Imath)
  target_link_libraries(celfx_io PRIVATE Imath::Imath)
endif()
