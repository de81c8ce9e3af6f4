# SPDX-License-Identifier: Apache-2.0
# celfx_add_plugin(<Name> SOURCES <files...> [LIBRARIES <libs...>])
#
# Builds plugins/<Name>/ into an OFX bundle laid out as the specification
# requires:
#   <Name>.ofx.bundle/Contents/Info.plist
#   <Name>.ofx.bundle/Contents/Linux-x86-64/<Name>.ofx
#   <Name>.ofx.bundle/Contents/Resources/<pluginIdentifier>.png   (icons/*.png)
# both in the build tree (${CELFX_BUNDLE_DIR}) and on install
# (<prefix>/OFX/Plugins). Golden cases in plugins/<Name>/cases/ are picked up
# by tests/golden.
function(celfx_add_plugin name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(bundle "${CELFX_BUNDLE_DIR}/${name}.ofx.bundle")
  set(target "celfx_plugin_${name}")
  add_library(${target} MODULE ${P_SOURCES})
  celfx_warnings(${target})
  # The node's own folder (its schema header); another node's is not there.
  file(RELATIVE_PATH folder "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}")
  celfx_module_headers(${target} "${folder}")
  target_link_libraries(${target} PRIVATE celfx_ofx_plugin ${P_LIBRARIES})
  set_target_properties(${target} PROPERTIES
    PREFIX "" OUTPUT_NAME "${name}" SUFFIX ".ofx"
    LIBRARY_OUTPUT_DIRECTORY "${bundle}/Contents/Linux-x86-64"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  # Only the OFX entry points leave the binary.
  target_link_options(${target} PRIVATE "-Wl,--version-script=${CELFX_OFX_VERSION_SCRIPT}" "-Wl,--no-undefined")

  set(CELFX_BUNDLE_NAME "${name}")
  configure_file("${CELFX_INFO_PLIST_IN}" "${bundle}/Contents/Info.plist" @ONLY)
  # The node's icons, plus the suite's group icon (Natron shows
  # Resources/<first group>.png on the menu entry).
  file(GLOB icons CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/icons/*.png")
  list(APPEND icons "${PROJECT_SOURCE_DIR}/share/icons/celfx.png")
  foreach(icon IN LISTS icons)
    get_filename_component(icon_name "${icon}" NAME)
    configure_file("${icon}" "${bundle}/Contents/Resources/${icon_name}" COPYONLY)
  endforeach()

  install(DIRECTORY "${bundle}" DESTINATION OFX/Plugins USE_SOURCE_PERMISSIONS)
  set_property(GLOBAL APPEND PROPERTY CELFX_PLUGIN_TARGETS ${target})
  set_property(GLOBAL APPEND PROPERTY CELFX_PLUGIN_DIRS "${CMAKE_CURRENT_SOURCE_DIR}")
endfunction()
