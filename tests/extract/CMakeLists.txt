# ISODATA's mechanism (row pool, cluster statistics, initial classes, pose window) is reached
# through extract/src/isodata_detail.hpp, not a public header.
set(keyscope_extract_private_headers ${KEYSCOPE_SOURCE_DIR}/extract/src)

keyscope_add_test(test_extract
  SOURCES test_reconstruct.cpp test_error.cpp test_distance.cpp test_threshold.cpp test_isodata.cpp
    test_initial_classes.cpp test_cluster_statistics.cpp test_row_pool.cpp test_tpose.cpp test_settings.cpp
    test_baselines.cpp test_rotation.cpp test_continuous.cpp test_glitches.cpp test_cubic.cpp test_row_products.cpp
  LIBS keyscope_extract)
target_include_directories(test_extract PRIVATE ${keyscope_extract_private_headers})

# The methods beyond the paper, each file after its source, and side by side (test_methods.cpp).
keyscope_add_test(test_methods
  SOURCES test_methods.cpp test_chord_cost.cpp test_optimal.cpp test_max_error.cpp test_simplify.cpp test_cubic_cost.cpp
    test_kmeans.cpp test_beyond.cpp test_pinned.cpp
  LIBS keyscope_extract)

# The pipeline on the real CMU clips: needs the motion layer's reader.
keyscope_add_test(test_extract_cmu
  SOURCES test_extract_cmu.cpp
  LIBS keyscope_motion keyscope_extract)

# The same methods on the real CMU clips (read with the motion layer's reader).
keyscope_add_test(test_methods_cmu
  SOURCES test_methods_cmu.cpp
  LIBS keyscope_extract keyscope_analysis)

# The cubic error budget against the search of every segment (random walks and CMU prefixes).
keyscope_add_test(test_cubic_budget
  SOURCES test_cubic_budget.cpp
  LIBS keyscope_extract keyscope_motion)

# Pose-space ISODATA's temporal candidate window, against the exhaustive oracle (synthetic and CMU).
keyscope_add_test(test_pose_window
  SOURCES test_pose_window.cpp
  LIBS keyscope_motion keyscope_extract)
target_include_directories(test_pose_window PRIVATE ${keyscope_extract_private_headers})

# ISODATA, the errors and the reconstruction on a WorkerPool: N threads bit for bit one
# thread, on the CMU clips (the pool's own tests: tests/base).
keyscope_add_test(test_workers_cmu
  SOURCES test_workers_cmu.cpp
  LIBS keyscope_motion keyscope_extract)

# Eq. 1's rotation reading on the CMU clips, and on the Bandai Namco clips when they are there
# (KEYSCOPE_BANDAI_NAMCO_DIR, tests/CMakeLists.txt; the test skips without them).
keyscope_add_test(test_rotation_distance
  SOURCES test_rotation_distance.cpp
  LIBS keyscope_motion keyscope_extract)

# The paper's Picture 1 (Eq. 2's minimum inside its curve) on the CMU clips, and on the Bandai
# Namco clips when they are there (KEYSCOPE_BANDAI_NAMCO_DIR, tests/CMakeLists.txt; skipped
# otherwise).
keyscope_add_test(test_threshold_real_clips
  SOURCES test_threshold_real_clips.cpp
  LIBS keyscope_analysis)
