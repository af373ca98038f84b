# keyscope_motion: the motion model (BVH reading and writing, skeleton, forward kinematics) and
# the atomic file writer every output goes through. No GL: tools and tests use motion without a
# context. May link keyscope_extract only.
add_library(keyscope_motion
  src/motion/version.cpp
  src/motion/clip.cpp
  src/motion/diagnostic.cpp
  src/motion/bvh_reader.cpp
  src/motion/bvh_writer.cpp
  src/motion/forward_kinematics.cpp
  src/motion/clip_analysis.cpp
  src/io/atomic_file.cpp
)
target_include_directories(keyscope_motion PUBLIC include)
target_link_libraries(keyscope_motion PUBLIC keyscope_extract Eigen3::Eigen
  PRIVATE FastFloat::fast_float keyscope_warnings)

# keyscope_render (the GL renderer) is added here by the viewer work; it may link
# keyscope_extract and keyscope_motion.
