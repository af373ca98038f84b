# keyscope_base: what the motion model and the key-frame library share, and nothing else: the
# channel matrix and the joint layout (motion_data.hpp), what the Euler filter removed
# (angle_continuity.hpp) and the worker pool (parallel.hpp).
# Eigen, std::thread and the standard library only; every other target may link it.
add_library(keyscope_base
  src/motion_data.cpp
  src/parallel.cpp
)
target_include_directories(keyscope_base PUBLIC include)
find_package(Threads REQUIRED)  # std::thread for WorkerPool
target_link_libraries(keyscope_base PUBLIC Eigen3::Eigen Threads::Threads PRIVATE keyscope_warnings)
