# Tests of core/io: layers, EXR/PNG reading and writing, sequences, checks.
celfx_add_gtest(test_core_io
  SOURCES test_layers.cpp test_exr_io.cpp test_exr_header.cpp test_real_files.cpp test_sequence.cpp test_validate.cpp
          test_number_text.cpp
  LIBRARIES celfx_io)
