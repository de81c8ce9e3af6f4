celfx_add_gtest(test_core_image
  SOURCES test_image.cpp
  LIBRARIES celfx_image)
