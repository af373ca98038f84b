# keyscope_bench: Google Benchmark, outside ctest. Each area appends its bench_*.cpp to the list.
# Run: build/tests/bench/keyscope_bench  (or --benchmark_filter=Isodata / Parse / Optimal for one family)
find_package(benchmark REQUIRED)
find_package(assimp REQUIRED)  # the baseline of bench_motion.cpp: Assimp's BVH import

add_executable(keyscope_bench
  bench_extract.cpp
  bench_motion.cpp
  bench_methods.cpp
  bench_viewer.cpp
  bench_panel_pictures.cpp
)
target_link_libraries(keyscope_bench PRIVATE keyscope_viewer_state keyscope_viewer_ui keyscope_motion keyscope_extract assimp::assimp
  benchmark::benchmark benchmark::benchmark_main keyscope_warnings)
target_compile_definitions(keyscope_bench PRIVATE
  KEYSCOPE_CMU_DIR="${KEYSCOPE_CMU_DIR}" KEYSCOPE_SOURCE_DIR="${KEYSCOPE_SOURCE_DIR}")
# BM_Parse01_03_KeyScopeOneThread reaches the reader's detail entry point (bvh_reader_detail.hpp).
target_include_directories(keyscope_bench PRIVATE ${KEYSCOPE_SOURCE_DIR}/engine/src/motion)
