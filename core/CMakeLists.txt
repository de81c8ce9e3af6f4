# SPDX-License-Identifier: Apache-2.0
# core/: host-agnostic library, one target per module. Nothing here knows OFX.
# Every core/<module>/ with a CMakeLists.txt is added (a module that needs an
# optional feature, such as the GPU, returns early by itself), so a new
# concept touches only its own folder.
file(GLOB celfx_core_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT celfx_core_dirs)
foreach(dir IN LISTS celfx_core_dirs)
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()
