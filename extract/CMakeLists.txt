# keyscope_extract: pure computation on plain matrices. Eigen and the standard library only:
# no GL, no files, no UI. Nothing else may be linked here.
add_library(keyscope_extract
  src/motion_data.cpp
  src/settings.cpp
  src/distance.cpp
  src/threshold.cpp
  src/isodata.cpp
  src/tpose.cpp
  src/rotation.cpp
  src/continuous.cpp
  src/glitches.cpp
  src/reconstruct.cpp
  src/error.cpp
  src/baselines.cpp
  src/methods.cpp
  src/chord_cost.cpp
  src/optimal.cpp
  src/simplify.cpp
  src/max_error.cpp
  src/kmeans.cpp
  src/beyond.cpp
  src/parallel.cpp
)
target_include_directories(keyscope_extract PUBLIC include)
find_package(Threads REQUIRED)  # std::thread for WorkerPool (parallel.hpp)
target_link_libraries(keyscope_extract PUBLIC Eigen3::Eigen Threads::Threads PRIVATE keyscope_warnings)
