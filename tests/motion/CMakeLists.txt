keyscope_add_test(test_motion
  SOURCES test_cmu_clips.cpp
  LIBS keyscope_motion)
