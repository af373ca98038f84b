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
  src/row_products.cpp
)
# The chord blocks' product kernels for AVX and AVX-512 (src/row_products.hpp) and the cubic's
# block kernel for AVX-512 (src/cubic_block.hpp), chosen at run time. Multiply and add must round
# apart, as in the SSE2 code they reproduce: no FMA.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_sources(keyscope_extract PRIVATE src/row_products_avx.cpp src/row_products_avx512.cpp src/cubic_block_avx512.cpp)
  set_source_files_properties(src/row_products_avx.cpp PROPERTIES COMPILE_OPTIONS "-mavx;-ffp-contract=off")
  set_source_files_properties(src/row_products_avx512.cpp src/cubic_block_avx512.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx512f;-ffp-contract=off")
  set_source_files_properties(src/row_products.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
  target_compile_definitions(keyscope_extract PRIVATE KEYSCOPE_ROW_PRODUCTS_X86=1)
endif()
target_include_directories(keyscope_extract PUBLIC include)
target_link_libraries(keyscope_extract PUBLIC keyscope_base Eigen3::Eigen PRIVATE keyscope_warnings)
