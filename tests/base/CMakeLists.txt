# keyscope_base: the joint layout's columns and the worker pool.
keyscope_add_test(test_base
  SOURCES test_motion_data.cpp test_parallel.cpp
  LIBS keyscope_base)
