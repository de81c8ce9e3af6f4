add_library(celfx_algo STATIC parallel.cpp parallel_hash.cpp blur.cpp over.cpp)
celfx_warnings(celfx_algo)
celfx_module_headers(celfx_algo core/algo)
target_link_libraries(celfx_algo PUBLIC celfx_image Threads::Threads)
