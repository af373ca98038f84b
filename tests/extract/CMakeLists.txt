keyscope_add_test(test_extract
  SOURCES test_motion_data.cpp
  LIBS keyscope_extract)

keyscope_add_test(test_methods
  SOURCES test_methods.cpp
  LIBS keyscope_extract)
