keyscope_add_test(test_extract
  SOURCES test_motion_data.cpp
  LIBS keyscope_extract)
