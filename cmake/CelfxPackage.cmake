# SPDX-License-Identifier: Apache-2.0
# `cmake --build <build> --target package`: the release tarball,
# dist/celfx-<version>-linux-x86_64.tar.gz, by scripts/package.sh (which says
# what goes in it). Included after every plugin is defined.
get_property(celfx_package_plugins GLOBAL PROPERTY CELFX_PLUGIN_TARGETS)
add_custom_target(package
  COMMAND ${CMAKE_COMMAND} -E env CELFX_PACKAGE_BUILT=1
          bash "${PROJECT_SOURCE_DIR}/scripts/package.sh" "${CMAKE_BINARY_DIR}" "${PROJECT_SOURCE_DIR}/dist"
  DEPENDS celfx ${celfx_package_plugins}
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" USES_TERMINAL VERBATIM)
