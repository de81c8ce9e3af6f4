# SPDX-License-Identifier: Apache-2.0
# The release (scripts/package.sh) and the version it carries.
#   version.*            celfx --version and each bundle's kOfxPropVersionLabel
#                        (read by our host, printed by `celfx info`) are the
#                        CMake project version
#   package.make         writes the release and extracts it into an empty
#                        folder (fixture of the tests below)
#   package.check        the ELF rules (check_package.py)
#   package.golden.*     every golden case through the extracted celfx, the
#                        build tree and the source's share/ hidden, against the
#                        same references as golden.* (--refs-only: the checks
#                        and variants are the node's, run by golden.*)
#   package.natron.*     one case per node in Natron with OFX_PLUGIN_PATH only
#                        at the extracted bundles (skipped without Natron)
#   package.isolation.*  the same cases with a different library of the
#                        original name of one the bundles carry loaded first
#   package.example      the release's example/example.sh, from the release
# Debian's interpreter, as tests/golden (its checks use python3-openimageio).
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

string(REPLACE "." "\\." version_re "${PROJECT_VERSION}")
add_test(NAME version.celfx COMMAND celfx --version)
set_tests_properties(version.celfx PROPERTIES PASS_REGULAR_EXPRESSION "^celfx ${version_re}\n$")
get_property(plugin_dirs GLOBAL PROPERTY CELFX_PLUGIN_DIRS)
foreach(dir IN LISTS plugin_dirs)
  get_filename_component(node "${dir}" NAME)
  add_test(NAME version.${node} COMMAND celfx info org.celfx.${node})
  set_tests_properties(version.${node} PROPERTIES PASS_REGULAR_EXPRESSION "\n  version: ${version_re}\n")
endforeach()

# A release is made from an optimised build only (package.sh refuses others).
if(NOT CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  return()
endif()

# Outside the build tree, which the runs hide: one folder per build tree.
string(SHA1 build_hash "${CMAKE_BINARY_DIR}")
string(SUBSTRING "${build_hash}" 0 8 build_hash)
set(work "/tmp/celfx-package-${build_hash}")
set(release "${work}/release")
set(no_ld_path ENVIRONMENT_MODIFICATION "LD_LIBRARY_PATH=unset:")

# The isolation test's stand-in: a library with the SONAME of one the bundles
# carry (OpenCV's imgproc, in AutoShade, ShadowCaster and HairInbetween),
# defining none of its symbols. Built here; make_package.sh copies it out of
# the build tree (which the runs hide) for LD_PRELOAD.
set(shim_soname "libopencv_imgproc.so.406")
set(shim "${CMAKE_CURRENT_BINARY_DIR}/shim/${shim_soname}")
add_custom_command(OUTPUT "${shim}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/shim"
  COMMAND ${CMAKE_C_COMPILER} -shared -fPIC "-Wl,-soname,${shim_soname}" -o "${shim}"
          "${CMAKE_CURRENT_SOURCE_DIR}/shim.c"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shim.c" VERBATIM)
add_custom_target(celfx_test_shim ALL DEPENDS "${shim}")

add_test(NAME package.make COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/make_package.sh"
         "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}" "${work}" "${shim}")
set_tests_properties(package.make PROPERTIES FIXTURES_SETUP celfx_release ${no_ld_path})

# The floors the README ("Installing") promises; check_package.py fails above them.
add_test(NAME package.check COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_package.py"
         "${release}" --max-glibc 2.36 --max-glibcxx 3.4.30)
set_tests_properties(package.check PROPERTIES FIXTURES_REQUIRED celfx_release)

# The release's example runs from the extracted folder (its own celfx, inputs).
add_test(NAME package.example COMMAND bash "${release}/example/example.sh"
         WORKING_DIRECTORY "${work}")
set_tests_properties(package.example PROPERTIES FIXTURES_REQUIRED celfx_release ${no_ld_path})

# The shim works: in the build tree's celfx, whose Debian libraries ask for
# the original name, a library is given the shim and stops at an undefined
# symbol. (Not covered: a host that has a library of the same *symbols*
# loaded globally interposes them on the carried copy's users, SONAME aside:
# the build tree's AutoShade.ofx loads in the release's celfx with the shim,
# its OpenCV symbols bound to the release's renamed OpenCV.)
add_test(NAME package.isolation_control COMMAND ${CMAKE_COMMAND} -E env "LD_PRELOAD=${shim}"
         "$<TARGET_FILE:celfx>" -v info org.celfx.AutoShade)
set_tests_properties(package.isolation_control PROPERTIES
  PASS_REGULAR_EXPRESSION "undefined symbol|symbol lookup error" ${no_ld_path})

# The same runner as the golden.* tests, pointed at the extracted release.
set(golden "${PROJECT_SOURCE_DIR}/tests/golden/run_golden.py")
# One case per node in Natron (the natron.* tests run every case with the
# build tree's bundles): AutoShade carries the same libraries as ShadowCaster;
# HairInbetween's SVG keys use the carried librsvg, cairo and glib in a Natron
# that has loaded Debian's own.
set(natron_cases Blur/tux_walk_alpha ShadowCaster/walk_default HairInbetween/svg_keys)
set(isolation_cases AutoShade/blob_default ShadowCaster/walk_default HairInbetween/svg_keys)
get_property(golden_cases GLOBAL PROPERTY CELFX_GOLDEN_CASES)  # plugins/<Node>/cases/<case>
foreach(case_dir IN LISTS golden_cases)
  get_filename_component(case "${case_dir}" NAME)
  get_filename_component(node "${case_dir}" DIRECTORY)
  get_filename_component(node "${node}" DIRECTORY)
  get_filename_component(node "${node}" NAME)
  set(cmd "${Python3_EXECUTABLE}" "${golden}" --celfx "${work}/tools/celfx"
      --idiff "$<TARGET_FILE:celfx-idiff>" --case "${case_dir}" --data "${CELFX_TEST_DATA}"
      --plugin-path "${release}/OFX/Plugins")
  add_test(NAME package.golden.${node}.${case} COMMAND ${cmd} --refs-only
           --out "${work}/out/golden/${node}/${case}")
  set_tests_properties(package.golden.${node}.${case} PROPERTIES
    FIXTURES_REQUIRED celfx_release SKIP_RETURN_CODE 77 ${no_ld_path})
  if("${node}/${case}" IN_LIST natron_cases)
    add_test(NAME package.natron.${node}.${case} COMMAND ${cmd} --host natron --natron "${CELFX_NATRON_DIR}"
             --out "${work}/out/natron/${node}/${case}")
    set_tests_properties(package.natron.${node}.${case} PROPERTIES
      FIXTURES_REQUIRED celfx_release SKIP_RETURN_CODE 77 RESOURCE_LOCK natron ${no_ld_path})
  endif()
  if("${node}/${case}" IN_LIST isolation_cases)
    add_test(NAME package.isolation.${node}.${case} COMMAND ${cmd} --refs-only
             --out "${work}/out/isolation/${node}/${case}")
    set_tests_properties(package.isolation.${node}.${case} PROPERTIES
      FIXTURES_REQUIRED celfx_release SKIP_RETURN_CODE 77
      ENVIRONMENT "CELFX_SHIM=${work}/tools/${shim_soname}" ${no_ld_path})
  endif()
endforeach()
