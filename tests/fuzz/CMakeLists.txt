# libFuzzer targets (configure with clang and -DKEYSCOPE_FUZZ=ON; scripts/fuzz.sh does it).
# The whole build then carries ASan + UBSan and coverage instrumentation (top CMakeLists); these
# executables add libFuzzer's driver. `keyscope_fuzzers` builds them all.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "KEYSCOPE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

add_custom_target(keyscope_fuzzers)

# keyscope_add_fuzzer(NAME SOURCES... LIBS lib...)
function(keyscope_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} keyscope_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(keyscope_fuzzers ${name})
endfunction()

keyscope_add_fuzzer(fuzz_bvh_read SOURCES fuzz_bvh_read.cpp LIBS keyscope_motion)
# The differential check reaches the reader's detail entry points (engine/src/motion/bvh_reader_detail.hpp).
target_include_directories(fuzz_bvh_read PRIVATE ${KEYSCOPE_SOURCE_DIR}/engine/src/motion)
keyscope_add_fuzzer(fuzz_bvh_roundtrip SOURCES fuzz_bvh_roundtrip.cpp LIBS keyscope_motion)
# The extraction target needs the paper's pipeline (extract/isodata.hpp).
if(EXISTS ${KEYSCOPE_SOURCE_DIR}/extract/include/keyscope/extract/isodata.hpp)
  keyscope_add_fuzzer(fuzz_extract SOURCES fuzz_extract.cpp LIBS keyscope_extract)
endif()
