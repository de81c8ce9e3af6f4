# SPDX-License-Identifier: Apache-2.0
# core/: host-agnostic library, one target per module. Nothing here knows OFX.
add_subdirectory(image)
add_subdirectory(io)
add_subdirectory(color)
add_subdirectory(algo)
add_subdirectory(effect)
add_subdirectory(matte)
add_subdirectory(shadow)
if(CELFX_ENABLE_GPU)
  add_subdirectory(gpu)
endif()
