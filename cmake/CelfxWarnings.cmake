# SPDX-License-Identifier: Apache-2.0
# celfx_warnings(<target>): the project's one warning policy.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-Wshadow=local CELFX_HAS_WSHADOW_LOCAL)
function(celfx_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wnon-virtual-dtor
                         -Wno-missing-field-initializers)
  if(CELFX_HAS_WSHADOW_LOCAL)
    target_compile_options(${target} PRIVATE -Wshadow=local)
  endif()
  if(CELFX_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
