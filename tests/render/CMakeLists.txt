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

# Pictures without GL: PNG reading and writing, the image comparison, the golden helper.
keyscope_add_test(test_render_image
  SOURCES test_image.cpp test_image_compare.cpp test_golden.cpp test_camera.cpp
  LIBS keyscope_render keyscope_test_golden)

# Through OSMesa: the loader, the offscreen context, ImGui's backend, the skeleton renderer and
# the screenshot tests (suites Screenshot*).
keyscope_add_test(test_render_gl
  SOURCES synthetic_figure.cpp test_offscreen.cpp test_imgui_offscreen.cpp test_skeleton_renderer.cpp
    test_cmu_screenshots.cpp
  LIBS keyscope_render keyscope_test_golden)
