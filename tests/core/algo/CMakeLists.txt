celfx_add_gtest(test_core_algo
  SOURCES test_blur.cpp test_blur_scratch.cpp test_over.cpp test_parallel.cpp test_lru_cache.cpp
  LIBRARIES celfx_algo)
