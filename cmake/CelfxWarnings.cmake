# SPDX-License-Identifier: Apache-2.0
# celfx_warnings(<target>): the project's one warning policy.
function(celfx_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local
                         -Wnon-virtual-dtor -Wno-missing-field-initializers)
  if(CELFX_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
