find_package(GTest REQUIRED)
include(GoogleTest)

# Real CMU clips from Debian's assimp-testmodels (installed by scripts/setup.sh). Tests that use
# them fail, not skip, when they are missing: the set-up is broken then.
set(KEYSCOPE_CMU_DIR "/usr/share/assimp/models/BVH" CACHE PATH "Folder of the assimp-testmodels BVH clips")

# keyscope_add_test(NAME SOURCES... LIBS lib...) : one GoogleTest executable, discovered by ctest.
function(keyscope_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock keyscope_warnings)
  target_compile_definitions(${name} PRIVATE
    KEYSCOPE_CMU_DIR="${KEYSCOPE_CMU_DIR}"
    KEYSCOPE_SOURCE_DIR="${KEYSCOPE_SOURCE_DIR}"
    KEYSCOPE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# One folder per layer; each adds its own tests.
foreach(dir extract motion render app corpus)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(KEYSCOPE_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# libFuzzer targets: only with clang and -DKEYSCOPE_FUZZ=ON (scripts/fuzz.sh).
if(KEYSCOPE_FUZZ)
  add_subdirectory(fuzz)
endif()
