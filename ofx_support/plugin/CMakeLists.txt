# SPDX-License-Identifier: Apache-2.0
# celfx_ofx_plugin: the plugin side of OpenFX. Turns the EffectDesc + Effect
# of every factory a bundle returns from celfx::ofx::bundle_effects()
# (bundle.h) into an OFX image-effect plugin. Linked into every bundle by
# celfx_add_plugin() (cmake/CelfxPlugin.cmake).
add_library(celfx_ofx_plugin STATIC
  entry.cpp
  suites.cpp
  coords.cpp
  describe.cpp
  params.cpp
  inputs.cpp
  pixels.cpp
  actions.cpp
  render.cpp
  planes.cpp)
celfx_warnings(celfx_ofx_plugin)
celfx_module_headers(celfx_ofx_plugin ofx_support/plugin)
target_link_libraries(celfx_ofx_plugin PUBLIC celfx_effect celfx_image celfx_ofx_abi Threads::Threads
  PRIVATE celfx_version)
set_target_properties(celfx_ofx_plugin PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# Nothing in a bundle's own code refers to the entry points, so the linker
# would leave entry.o in the archive: make every module that links this
# library pull them in.
target_link_options(celfx_ofx_plugin INTERFACE
  "LINKER:--undefined=OfxGetNumberOfPlugins"
  "LINKER:--undefined=OfxGetPlugin"
  "LINKER:--undefined=OfxSetHost")

# Read by celfx_add_plugin().
set(CELFX_OFX_VERSION_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/ofx_exports.map" CACHE INTERNAL "")
set(CELFX_INFO_PLIST_IN "${CMAKE_CURRENT_SOURCE_DIR}/Info.plist.in" CACHE INTERNAL "")
