find_package(GTest REQUIRED)
include(GoogleTest)

# Real CMU clips from Debian's assimp-testmodels (installed by scripts/setup.sh). Tests that use
# them fail, not skip, when they are missing: the set-up is broken then.
set(KEYSCOPE_CMU_DIR "/usr/share/assimp/models/BVH" CACHE PATH "Folder of the assimp-testmodels BVH clips")

# The Bandai Namco clips (CC BY-NC 4.0): a shared corpus beside the repository, read where it is
# and never copied in. Every test that uses them reads this one folder (KEYSCOPE_BANDAI_NAMCO_DIR)
# and skips, saying so, when it is absent (a fresh clone).
get_filename_component(keyscope_bandai_namco_default "${KEYSCOPE_SOURCE_DIR}/../shared/corpus/bandai-namco" ABSOLUTE)
set(KEYSCOPE_BANDAI_NAMCO_DIR "${keyscope_bandai_namco_default}" CACHE PATH
  "Folder of the Bandai Namco Research Motion Dataset clips (optional)")

# Sanitizer build (-DKEYSCOPE_SANITIZE=ON, scripts/test.sh): every test runs with LeakSanitizer's
# suppressions of Mesa's own leaks (sanitize/lsan.supp; nothing of ours is suppressed, see
# sanitize/CMakeLists.txt), and a test that opens a GLFW window runs with Mesa's DRI driver kept
# loaded to the end (sanitize/keep_gl_driver_loaded.sh says why). Empty in a normal build.
# keyscope_add_test passes KEYSCOPE_TEST_ENVIRONMENT on; a test made with add_test must set it
# itself (PROPERTIES ENVIRONMENT "${KEYSCOPE_TEST_ENVIRONMENT}"), and a window test runs through
# ${KEYSCOPE_WITH_XVFB}.
set(KEYSCOPE_TEST_ENVIRONMENT "")
set(KEYSCOPE_WITH_XVFB ${CMAKE_CURRENT_SOURCE_DIR}/render/with_xvfb.sh)
if(KEYSCOPE_SANITIZE)
  set(KEYSCOPE_LSAN_SUPPRESSIONS ${CMAKE_CURRENT_SOURCE_DIR}/sanitize/lsan.supp)
  set(KEYSCOPE_TEST_ENVIRONMENT "LSAN_OPTIONS=suppressions=${KEYSCOPE_LSAN_SUPPRESSIONS}")
  if(KEYSCOPE_BUILD_VIEWER)
    find_file(KEYSCOPE_GL_DRIVER swrast_dri.so PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri
      NO_DEFAULT_PATH DOC "Mesa's DRI driver a GLFW window loads (libgl1-mesa-dri)")
    if(NOT KEYSCOPE_GL_DRIVER)
      message(FATAL_ERROR "swrast_dri.so not found: install libgl1-mesa-dri or set KEYSCOPE_GL_DRIVER")
    endif()
    list(APPEND KEYSCOPE_WITH_XVFB ${CMAKE_CURRENT_SOURCE_DIR}/sanitize/keep_gl_driver_loaded.sh
      ${KEYSCOPE_GL_DRIVER})
  endif()
endif()

# keyscope_add_test(NAME SOURCES... LIBS lib...) : one GoogleTest executable, discovered by ctest.
function(keyscope_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock keyscope_warnings)
  target_compile_definitions(${name} PRIVATE
    KEYSCOPE_CMU_DIR="${KEYSCOPE_CMU_DIR}"
    KEYSCOPE_BANDAI_NAMCO_DIR="${KEYSCOPE_BANDAI_NAMCO_DIR}"
    KEYSCOPE_SOURCE_DIR="${KEYSCOPE_SOURCE_DIR}"
    KEYSCOPE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600 ENVIRONMENT "${KEYSCOPE_TEST_ENVIRONMENT}")
endfunction()

# One folder per layer; each adds its own tests.
foreach(dir base extract motion render app gltf corpus sanitize)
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
