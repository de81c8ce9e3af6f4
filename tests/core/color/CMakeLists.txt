# Owned by the color module.
celfx_add_gtest(test_core_color
  SOURCES test_color.cpp
  LIBRARIES celfx_color Threads::Threads)
