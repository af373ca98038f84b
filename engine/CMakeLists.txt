# keyscope_motion: the motion model (BVH reading and writing, skeleton, forward kinematics).
# No GL: tools and tests use motion without a context. May link keyscope_extract only.
add_library(keyscope_motion
  src/motion/version.cpp
)
target_include_directories(keyscope_motion PUBLIC include)
target_link_libraries(keyscope_motion PUBLIC keyscope_extract Eigen3::Eigen
  PRIVATE FastFloat::fast_float keyscope_warnings)

# keyscope_render (the GL renderer) is added here by the viewer work; it may link
# keyscope_extract and keyscope_motion.
