# keyscope_bench: Google Benchmark, outside ctest. Each area appends its bench_*.cpp to the list.
# Run: build/tests/bench/keyscope_bench  (or --benchmark_filter=Isodata for one family)
find_package(benchmark REQUIRED)

add_executable(keyscope_bench
  bench_extract.cpp
)
target_link_libraries(keyscope_bench PRIVATE keyscope_motion keyscope_extract
  benchmark::benchmark benchmark::benchmark_main keyscope_warnings)
target_compile_definitions(keyscope_bench PRIVATE
  KEYSCOPE_CMU_DIR="${KEYSCOPE_CMU_DIR}" KEYSCOPE_SOURCE_DIR="${KEYSCOPE_SOURCE_DIR}")
