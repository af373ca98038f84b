if(NOT KEYSCOPE_BUILD_VIEWER)
  return()
endif()

# keyscope_test_golden: the golden-picture helper (golden.hpp: EXPECT_MATCHES_GOLDEN) for every
# screenshot test, render's and app's. Goldens live in tests/golden/.
add_library(keyscope_test_golden STATIC golden.cpp)
target_include_directories(keyscope_test_golden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(keyscope_test_golden PUBLIC keyscope_render GTest::gtest PRIVATE keyscope_warnings)
target_compile_definitions(keyscope_test_golden PRIVATE
  KEYSCOPE_SOURCE_DIR="${KEYSCOPE_SOURCE_DIR}"
  KEYSCOPE_BINARY_DIR="${CMAKE_BINARY_DIR}")

# Without GL: PNG reading and writing, the image comparison, the golden helper, the camera,
# the renderer's instanced meshes and instances, the present's box, the sky/ground split, the
# pose from a clip, where the shaders are.
keyscope_add_test(test_render_image
  SOURCES test_image.cpp test_image_compare.cpp test_golden.cpp test_camera.cpp test_instance_meshes.cpp
    test_present_box.cpp test_scene_math.cpp test_skeleton_instances.cpp test_motion_pose.cpp test_shaders.cpp
  LIBS keyscope_render keyscope_test_golden)
# The renderer's instances are reached through engine/src/render/skeleton_instances.hpp.
target_include_directories(test_render_image PRIVATE ${KEYSCOPE_SOURCE_DIR}/engine/src/render)

# Through OSMesa: the offscreen context, the loader, the read-back, ImGui's backend, the skeleton
# renderer and the screenshot tests (suites Screenshot*).
keyscope_add_test(test_render_gl
  SOURCES synthetic_figure.cpp test_offscreen_context.cpp test_gl.cpp test_readback.cpp test_imgui_backend.cpp
    test_skeleton_renderer.cpp test_cmu_screenshots.cpp test_shader_program.cpp
  LIBS keyscope_render keyscope_test_golden)

# Without libOSMesa: offscreen_context.cpp built again with a soname and a path that do not exist
# (its object comes before libkeyscope_render's), so the constructor must throw, naming the
# library and the loader's reason.
keyscope_add_test(test_offscreen_no_osmesa
  SOURCES test_offscreen_no_osmesa.cpp ${KEYSCOPE_SOURCE_DIR}/engine/src/render/offscreen_context.cpp
  LIBS keyscope_render keyscope_osmesa_headers ${CMAKE_DL_LIBS})
target_compile_definitions(test_offscreen_no_osmesa PRIVATE
  KEYSCOPE_OSMESA_SONAME="libkeyscope_no_osmesa.so.0"
  KEYSCOPE_OSMESA_PATH="/nonexistent/libkeyscope_no_osmesa.so.0")

# The GLFW window path, under Xvfb (package xvfb, scripts/packages.txt): one ctest entry running
# the whole executable on a virtual display of its own (with_xvfb.sh: Xvfb picks a free display
# number, so parallel tests never race for one as xvfb-run -a can).
find_program(KEYSCOPE_XVFB Xvfb REQUIRED)
add_executable(test_render_window synthetic_figure.cpp test_window_context.cpp)
target_link_libraries(test_render_window PRIVATE keyscope_render keyscope_test_golden GTest::gtest GTest::gtest_main
  keyscope_warnings)
target_compile_definitions(test_render_window PRIVATE
  KEYSCOPE_SOURCE_DIR="${KEYSCOPE_SOURCE_DIR}" KEYSCOPE_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_test(NAME ScreenshotWindow.UnderXvfb
  COMMAND ${KEYSCOPE_WITH_XVFB} $<TARGET_FILE:test_render_window>)
set_tests_properties(ScreenshotWindow.UnderXvfb PROPERTIES TIMEOUT 300
  ENVIRONMENT "${KEYSCOPE_TEST_ENVIRONMENT}")

# The renderer's benchmark (Google Benchmark, not in ctest): the viewport on CMU 01_03 at
# 1280x720 under OSMesa, against a clear + finish baseline of the same run.
#   build/tests/render/keyscope_bench_render
if(KEYSCOPE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(keyscope_bench_render ${CMAKE_CURRENT_SOURCE_DIR}/../bench/bench_render.cpp)
  target_link_libraries(keyscope_bench_render PRIVATE keyscope_render benchmark::benchmark
    benchmark::benchmark_main keyscope_warnings)
  target_compile_definitions(keyscope_bench_render PRIVATE KEYSCOPE_CMU_DIR="${KEYSCOPE_CMU_DIR}")
endif()
