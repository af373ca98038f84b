# keyscope_base (base/): the types and the worker pool the motion model shares with this library.
add_subdirectory(base)

# keyscope_extract: pure computation on plain matrices. keyscope_base, Eigen and the standard
# library only: no GL, no files, no UI. Nothing else may be linked here.
add_library(keyscope_extract
  src/settings.cpp
  src/distance.cpp
  src/threshold.cpp
  src/isodata.cpp
  src/initial_classes.cpp
  src/cluster_statistics.cpp
  src/row_pool.cpp
  src/pose_window.cpp
  src/tpose.cpp
  src/rotation.cpp
  src/continuous.cpp
  src/glitches.cpp
  src/reconstruct.cpp
  src/cubic.cpp
  src/cubic_cost.cpp
  src/error.cpp
  src/baselines.cpp
  src/methods.cpp
  src/chord_cost.cpp
  src/optimal.cpp
  src/simplify.cpp
  src/max_error.cpp
  src/kmeans.cpp
  src/beyond.cpp
)
target_include_directories(keyscope_extract PUBLIC include)
target_link_libraries(keyscope_extract PUBLIC keyscope_base Eigen3::Eigen PRIVATE keyscope_warnings)
