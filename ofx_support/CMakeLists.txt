add_subdirectory(abi)
add_subdirectory(plugin)
add_subdirectory(host)
add_subdirectory(runner)
