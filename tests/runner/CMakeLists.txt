# The celfx command line, run as a user runs it, through the real bundles.
celfx_add_gtest(test_runner SOURCES test_command_line.cpp test_celfx_cli.cpp test_frame_writer.cpp
                LIBRARIES celfx_runner celfx_test_harness)
add_dependencies(test_runner celfx)
get_property(plugin_targets GLOBAL PROPERTY CELFX_PLUGIN_TARGETS)
if(plugin_targets)
  add_dependencies(test_runner ${plugin_targets})
endif()
if(TARGET celfx_test_CInvert)  # CelfxCli.ChainsAThirdPartyPlugin runs it
  add_dependencies(test_runner celfx_test_CInvert)
endif()
target_compile_definitions(test_runner PRIVATE CELFX_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins")
