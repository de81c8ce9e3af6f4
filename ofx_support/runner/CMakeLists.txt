# SPDX-License-Identifier: Apache-2.0
# The celfx command-line runner: a library (tested on its own) and the tool.
add_library(celfx_runner STATIC command_line.cpp param_text.cpp inputs.cpp pipeline.cpp output.cpp frame_writer.cpp
            resume.cpp openjd_bundle.cpp)
celfx_warnings(celfx_runner)
celfx_module_headers(celfx_runner ofx_support/runner)
target_link_libraries(celfx_runner PUBLIC celfx_ofx_host celfx_io celfx_color celfx_effect celfx_ofx_abi)

add_executable(celfx main.cpp)
celfx_warnings(celfx)
target_link_libraries(celfx PRIVATE celfx_runner celfx_version)
install(TARGETS celfx RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
