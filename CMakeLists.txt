cmake_minimum_required(VERSION 3.25)
project(KeyScope VERSION 0.1.0 LANGUAGES C CXX)

# Release unless told otherwise: the benchmarks and the viewer's frame budget assume it.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(KEYSCOPE_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(KEYSCOPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KEYSCOPE_TSAN "Build with ThreadSanitizer (scripts/test.sh runs the threaded tests with it)" OFF)
option(KEYSCOPE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(KEYSCOPE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(KEYSCOPE_BUILD_BENCH "Build keyscope_bench (Google Benchmark)" ON)
option(KEYSCOPE_BUILD_VIEWER "Build the GL renderer and the viewer" ON)

# Warnings for the project's own targets only (never for third-party sources).
add_library(keyscope_warnings INTERFACE)
target_compile_options(keyscope_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${KEYSCOPE_WERROR}>:-Werror>)

if(KEYSCOPE_SANITIZE OR KEYSCOPE_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(KEYSCOPE_TSAN)
  if(KEYSCOPE_SANITIZE OR KEYSCOPE_FUZZ)
    message(FATAL_ERROR "KEYSCOPE_TSAN does not combine with KEYSCOPE_SANITIZE or KEYSCOPE_FUZZ (ASan)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(KEYSCOPE_FUZZ)
  # Coverage feedback for libFuzzer in every library the fuzz targets link (tests/fuzz/).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(FastFloat REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)

set(KEYSCOPE_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(extract)
add_subdirectory(engine)
add_subdirectory(app)

if(KEYSCOPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
