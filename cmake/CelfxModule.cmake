# SPDX-License-Identifier: Apache-2.0
# celfx_module_headers(<target> <path>...): <target> exports exactly <path>
# (folders or files, relative to the repository root) and nothing else.
#
# Sources include headers by their path from the root ("core/io/layers.h"),
# so that a name says where it lives. The root itself is never an include
# directory: each target gets a root of its own in the build tree,
# build/include/<target>/, holding only links to its own paths, and exports
# that (PUBLIC; INTERFACE for an interface library). A target so sees the
# headers of itself and of what it links, and no others: core including
# ofx_support, one plugin including another, or a module including a module
# it does not link fails to compile ("No such file"), which
# tests/layering checks.
function(celfx_module_headers target)
  set(root "${CMAKE_BINARY_DIR}/include/${target}")
  foreach(rel IN LISTS ARGN)
    set(source "${PROJECT_SOURCE_DIR}/${rel}")
    set(link "${root}/${rel}")
    if(NOT EXISTS "${source}")
      message(FATAL_ERROR "celfx_module_headers(${target}): ${rel} does not exist")
    endif()
    if(IS_SYMLINK "${link}")
      file(READ_SYMLINK "${link}" was)
      if(NOT was STREQUAL source)
        file(REMOVE "${link}")
      endif()
    endif()
    if(NOT IS_SYMLINK "${link}")
      get_filename_component(parent "${link}" DIRECTORY)
      file(MAKE_DIRECTORY "${parent}")
      file(CREATE_LINK "${source}" "${link}" SYMBOLIC)
    endif()
  endforeach()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE "${root}")
  else()
    target_include_directories(${target} PUBLIC "${root}")
  endif()
endfunction()
