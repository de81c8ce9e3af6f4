# Owned by the color module.

# Debian 12 installs OpenColorIO's CMake package in /usr/share/cmake, from
# where it computes its prefix as "/" and exports the include directory
# "/include", which CMake rejects at generate time. Drop include directories
# that do not exist; the headers are in /usr/include, searched anyway.
get_target_property(_celfx_ocio_inc OpenColorIO::OpenColorIO INTERFACE_INCLUDE_DIRECTORIES)
if(_celfx_ocio_inc)
  set(_celfx_ocio_inc_ok "")
  foreach(dir IN LISTS _celfx_ocio_inc)
    if(EXISTS "${dir}" OR dir MATCHES "^\\$<")
      list(APPEND _celfx_ocio_inc_ok "${dir}")
    endif()
  endforeach()
  set_property(TARGET OpenColorIO::OpenColorIO PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${_celfx_ocio_inc_ok}")
endif()

add_library(celfx_color STATIC color.cpp)
celfx_warnings(celfx_color)
celfx_module_headers(celfx_color core/color)
target_link_libraries(celfx_color PUBLIC celfx_image OpenColorIO::OpenColorIO PRIVATE Threads::Threads)
# The source-tree copy of the shipped config: found by binaries run from the
# build tree. Installed binaries find the installed copy first, at
# <exe dir>/../share/celfx/ocio/config.ocio (see ColorConfig::shipped_config_path).
target_compile_definitions(celfx_color PRIVATE
  CELFX_SOURCE_OCIO_CONFIG="${PROJECT_SOURCE_DIR}/share/ocio/config.ocio")

install(DIRECTORY "${PROJECT_SOURCE_DIR}/share/ocio/"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/celfx/ocio"
        FILES_MATCHING PATTERN "config.ocio" PATTERN "README.md")
