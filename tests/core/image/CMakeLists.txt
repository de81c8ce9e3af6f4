celfx_add_gtest(test_core_image
  SOURCES test_image.cpp test_components.cpp
  LIBRARIES celfx_image)
