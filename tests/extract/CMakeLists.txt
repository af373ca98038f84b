keyscope_add_test(test_extract
  SOURCES test_motion_data.cpp test_reconstruct.cpp test_pipeline.cpp test_baselines.cpp
  LIBS keyscope_extract)

keyscope_add_test(test_methods
  SOURCES test_methods.cpp
  LIBS keyscope_extract)
