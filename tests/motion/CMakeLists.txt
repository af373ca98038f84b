# keyscope_extract: the reconstructions the forward kinematics are checked on.
keyscope_add_test(test_motion
  SOURCES
    test_cmu_clips.cpp
    test_bvh_reader_variants.cpp
    test_bvh_reader_errors.cpp
    test_bvh_reader_paths.cpp
    test_bvh_text.cpp
    test_bvh_writer.cpp
    test_clip.cpp
    test_clip_analysis.cpp
    test_diagnostic.cpp
    test_forward_kinematics.cpp
    test_position_channels.cpp
    test_atomic_file.cpp
  LIBS keyscope_motion keyscope_extract FastFloat::fast_float)
# The reader's lexical pieces are reached through engine/src/motion/bvh_text.hpp, not a public header.
target_include_directories(test_motion PRIVATE ${KEYSCOPE_SOURCE_DIR}/engine/src/motion)

