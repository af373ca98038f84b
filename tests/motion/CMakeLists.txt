keyscope_add_test(test_motion
  SOURCES
    test_cmu_clips.cpp
    test_bvh_variants.cpp
    test_bvh_errors.cpp
    test_forward_kinematics.cpp
    test_position_channels.cpp
    test_writer_and_model.cpp
  LIBS keyscope_motion FastFloat::fast_float)

