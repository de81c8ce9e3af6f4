# SPDX-License-Identifier: Apache-2.0
# celfx_ofx_host: the OpenFX host library (see host.h).
find_package(pugixml REQUIRED)

add_library(celfx_ofx_host STATIC
  action.cpp
  actions.cpp
  host_suites.cpp
  image_effect.cpp
  images.cpp
  instance.cpp
  loader.cpp
  memory.cpp
  messages.cpp
  misc.cpp
  params.cpp
  plugin.cpp
  prop_defs.cpp
  properties.cpp
  threads.cpp)
celfx_warnings(celfx_ofx_host)
celfx_module_headers(celfx_ofx_host ofx_support/host)
target_link_libraries(celfx_ofx_host
  PUBLIC celfx_image celfx_ofx_abi
  PRIVATE celfx_version pugixml::pugixml ${CMAKE_DL_LIBS} Threads::Threads)
