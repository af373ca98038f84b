# UI-state tests of the viewer: no pixels, no GL.
keyscope_add_test(test_viewer_state
  SOURCES test_playback.cpp test_viewer_state.cpp test_viewer_runs.cpp test_scene.cpp
  LIBS keyscope_viewer_ui)

# The analysis core (app/analysis) on the CMU clips: loading, runs, typed errors. No GL.
keyscope_add_test(test_analysis
  SOURCES test_analysis.cpp
  LIBS keyscope_analysis)
keyscope_add_test(test_clip_checks
  SOURCES test_clip_checks.cpp
  LIBS keyscope_analysis)

# `keyscope extract`, `compare`, `table` end to end on the CMU clips (runs the built binary).
keyscope_add_test(test_cli_extract
  SOURCES test_cli_extract.cpp test_cli_pins.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_extract keyscope)

# Bad options of every command: one line on stderr, exit 2 (runs the built binary).
keyscope_add_test(test_cli_bad_options
  SOURCES test_cli_bad_options.cpp)
add_dependencies(test_cli_bad_options keyscope)
if(TARGET keyscope_viewer_gl)  # the same condition that gives keyscope its view and render
  target_compile_definitions(test_cli_bad_options PRIVATE KEYSCOPE_HAS_VIEWER=1)
endif()

# libOSMesa and libLLVM are loaded only when something is drawn offscreen: `keyscope extract`,
# `info` and `--help` never map them, `keyscope render` does (runs the built binary under
# LD_DEBUG=libs).
keyscope_add_test(test_cli_lazy_osmesa
  SOURCES test_cli_lazy_osmesa.cpp)
add_dependencies(test_cli_lazy_osmesa keyscope)
if(TARGET keyscope_viewer_gl)  # the same condition that gives keyscope its render command
  target_compile_definitions(test_cli_lazy_osmesa PRIVATE KEYSCOPE_HAS_VIEWER=1)
endif()

# keyscope starts itself again once with glibc's huge-page tunable (app/huge_pages.hpp): the
# decision, the restart on the built binary (LD_DEBUG=libs), the same results without it.
keyscope_add_test(test_huge_pages
  SOURCES test_huge_pages.cpp
  LIBS keyscope_cli_support)
add_dependencies(test_huge_pages keyscope)

# batch, reduce and compare end to end (runs the built keyscope executable).
keyscope_add_test(test_cli_methods
  SOURCES test_cli_methods.cpp test_cli_compare.cpp
  LIBS keyscope_analysis nlohmann_json::nlohmann_json)
add_dependencies(test_cli_methods keyscope)

# The same state on the real reader and extraction library (CMU clips).
keyscope_add_test(test_viewer_library
  SOURCES test_viewer_library.cpp test_viewer_export.cpp
  LIBS keyscope_viewer_state nlohmann_json::nlohmann_json)
# The exports and the error budget are checked against the built keyscope's extract, export,
# reduce and batch.
add_dependencies(test_viewer_library keyscope)

# The viewer's input: the real panels driven through ImGui's input (mouse, keys through the GLFW
# backend's key map, typed text) and files dropped on the window; no GL, no window.
keyscope_add_test(test_viewer_input
  SOURCES test_viewer_input.cpp test_dropped_files.cpp
  LIBS keyscope_viewer_ui)

# What the host's partial redraws rest on, without GL (so the sanitizer build and a build without
# the viewer run it too): pixel boxes and their merging, and the damage tracker on ImGui's draw
# data made without a renderer.
keyscope_add_test(test_viewer_damage
  SOURCES test_damage_boxes.cpp test_draw_damage.cpp
  LIBS keyscope_viewer_damage)

# The panels at 1024x600 and up (suite ViewerLayout): nothing cut off, by ImGui's own measures of
# the real panels' windows, tables, tabs and toolbar controls; no GL.
keyscope_add_test(test_viewer_layout
  SOURCES test_viewer_layout.cpp
  LIBS keyscope_viewer_ui)

# The panels' pictures (timeline data layer, threshold curve) rasterized on the CPU, and the
# real timeline's picture through the real panels; no GL.
keyscope_add_test(test_panel_pictures
  SOURCES test_panel_pictures.cpp
  LIBS keyscope_viewer_ui)

if(TARGET keyscope_viewer_gl)
  # Screenshot tests of the viewer's panels through OSMesa (suite ScreenshotViewer), against
  # goldens in tests/golden/viewer_*.png and keyscope_render_*.png; pictures in
  # <build>/screenshots/. The panels' numbers as printed text (panel_text.hpp) against the
  # built keyscope's extract and compare JSON.
  keyscope_add_test(test_viewer_screens
    SOURCES test_viewer_screens.cpp
    LIBS keyscope_viewer_gl keyscope_test_golden nlohmann_json::nlohmann_json)
  add_dependencies(test_viewer_screens keyscope)  # runs `keyscope render` too

  # The host drawing in place into a framebuffer that keeps its pixels (the window's --present
  # regions path), through OSMesa: the picture a fresh host draws, nothing outside its boxes.
  keyscope_add_test(test_viewer_persistent
    SOURCES test_viewer_persistent.cpp
    LIBS keyscope_viewer_gl)

  # `keyscope compare --plot`: the charts on known data and on 01_01 (suite ScreenshotComparePlot),
  # goldens tests/golden/compare_plot_*.png.
  keyscope_add_test(test_compare_plot
    SOURCES test_compare_plot.cpp
    LIBS keyscope_plot keyscope_test_golden)
  add_dependencies(test_compare_plot keyscope)
  if(KEYSCOPE_PLOT_FONT)  # the test maps values to pixels with the chart font's size
    target_compile_definitions(test_compare_plot PRIVATE KEYSCOPE_PLOT_FONT="${KEYSCOPE_PLOT_FONT}")
  endif()

  # The window under Xvfb: opens a clip, plays, loads a second clip half-way, saves its last
  # frame and exits 0. On a display of its own (render's with_xvfb.sh: no race between parallel
  # tests; the prefix KEYSCOPE_WITH_XVFB comes from tests/CMakeLists.txt). expect_lines.sh fails
  # the test on another exit code or a missing line (PASS_REGULAR_EXPRESSION would pass a crash
  # after the line).
  set(KEYSCOPE_EXPECT_LINES ${CMAKE_CURRENT_SOURCE_DIR}/expect_lines.sh)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/screenshots)  # the smoke test's last frame goes there
  set(smoke_screenshot ${CMAKE_BINARY_DIR}/screenshots/viewer_window_xvfb_01_03.png)
  add_test(NAME viewer_window_smoke
    COMMAND ${KEYSCOPE_EXPECT_LINES}
      "screenshot saved to ${smoke_screenshot}"
      "ran 40 frames; clip ${KEYSCOPE_CMU_DIR}/01_03.bvh"
      --
      ${KEYSCOPE_WITH_XVFB}
      $<TARGET_FILE:keyscope> view ${KEYSCOPE_CMU_DIR}/01_01.bvh --frames 40 --then ${KEYSCOPE_CMU_DIR}/01_03.bvh
      --screenshot ${smoke_screenshot})
  set_tests_properties(viewer_window_smoke PROPERTIES TIMEOUT 300 ENVIRONMENT "${KEYSCOPE_TEST_ENVIRONMENT}")
  # --bench-frame-log: every frame's figures in a CSV, checked row by row (check_frame_log.sh);
  # and a log that cannot be written is an error that names the file, exit 1.
  set(frame_log ${CMAKE_BINARY_DIR}/screenshots/viewer_frame_log_01_01.csv)
  add_test(NAME viewer_bench_frame_log
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_frame_log.sh 40 3 ${frame_log} --
      ${KEYSCOPE_WITH_XVFB}
      $<TARGET_FILE:keyscope> view ${KEYSCOPE_CMU_DIR}/01_01.bvh --bench-frames 40 --bench-weight-changes 3
      --bench-frame-log ${frame_log})
  set_tests_properties(viewer_bench_frame_log PROPERTIES TIMEOUT 300 ENVIRONMENT "${KEYSCOPE_TEST_ENVIRONMENT}")
  set(unwritable_log ${CMAKE_BINARY_DIR}/no-such-folder/frames.csv)
  add_test(NAME viewer_bench_frame_log_unwritable
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_frame_log.sh unwritable 0 ${unwritable_log} --
      ${KEYSCOPE_WITH_XVFB}
      $<TARGET_FILE:keyscope> view ${KEYSCOPE_CMU_DIR}/01_01.bvh --bench-frames 3 --bench-frame-log ${unwritable_log})
  set_tests_properties(viewer_bench_frame_log_unwritable PROPERTIES TIMEOUT 300
    ENVIRONMENT "${KEYSCOPE_TEST_ENVIRONMENT}")
  # A viewer started on a long clip (01_01's rows to 6,000 frames) has llvmpipe rasterize on the
  # drawing thread (no rasterizer thread in the process), unless LP_NUM_THREADS is the user's;
  # on a short clip the driver keeps its default.
  add_test(NAME viewer_long_clip_rasterizes_on_drawing_thread
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_rasterizer_threads.sh ${KEYSCOPE_SOURCE_DIR}/scripts/make-long-clip.sh
      ${KEYSCOPE_CMU_DIR}/01_01.bvh -- ${KEYSCOPE_WITH_XVFB} $<TARGET_FILE:keyscope>)
  set_tests_properties(viewer_long_clip_rasterizes_on_drawing_thread PROPERTIES TIMEOUT 300
    ENVIRONMENT "${KEYSCOPE_TEST_ENVIRONMENT}")
  # The viewer's keys through the real GLFW platform backend in a hidden window (suite
  # ViewerWindowInput): the input tests' key map is the backend's.
  add_executable(test_viewer_window_input test_viewer_window_input.cpp)
  target_link_libraries(test_viewer_window_input PRIVATE keyscope_viewer_ui keyscope_render
    GTest::gtest GTest::gtest_main keyscope_warnings)
  target_compile_definitions(test_viewer_window_input PRIVATE KEYSCOPE_CMU_DIR="${KEYSCOPE_CMU_DIR}")
  add_test(NAME ViewerWindowInput.UnderXvfb
    COMMAND ${KEYSCOPE_WITH_XVFB} $<TARGET_FILE:test_viewer_window_input>)
  set_tests_properties(ViewerWindowInput.UnderXvfb PROPERTIES TIMEOUT 300
    ENVIRONMENT "${KEYSCOPE_TEST_ENVIRONMENT}")

  # The window presenting regions (suite WindowPresentRegions), read back from the X server with
  # Xlib: every frame shows whole from its changed boxes.
  pkg_check_modules(X11 REQUIRED IMPORTED_TARGET x11)
  add_executable(test_viewer_window_present test_viewer_window_present.cpp)
  target_link_libraries(test_viewer_window_present PRIVATE keyscope_viewer_gl keyscope_render PkgConfig::X11
    GTest::gtest GTest::gtest_main keyscope_warnings)
  target_compile_definitions(test_viewer_window_present PRIVATE KEYSCOPE_CMU_DIR="${KEYSCOPE_CMU_DIR}")
  add_test(NAME WindowPresentRegions.UnderXvfb
    COMMAND ${KEYSCOPE_WITH_XVFB} $<TARGET_FILE:test_viewer_window_present>)
  set_tests_properties(WindowPresentRegions.UnderXvfb PROPERTIES TIMEOUT 300
    ENVIRONMENT "${KEYSCOPE_TEST_ENVIRONMENT}")

  # A second file that does not read: the window says why, keeps the first clip and still exits 0.
  add_test(NAME viewer_window_bad_second_file
    COMMAND ${KEYSCOPE_EXPECT_LINES}
      "/no/such/file.bvh: cannot read the file: no such file"
      "ran 20 frames; clip ${KEYSCOPE_CMU_DIR}/01_01.bvh"
      --
      ${KEYSCOPE_WITH_XVFB}
      $<TARGET_FILE:keyscope> view ${KEYSCOPE_CMU_DIR}/01_01.bvh --frames 20 --then /no/such/file.bvh)
  set_tests_properties(viewer_window_bad_second_file PROPERTIES TIMEOUT 300
    ENVIRONMENT "${KEYSCOPE_TEST_ENVIRONMENT}")
endif()

# scripts/frame-silences.awk (scripts/attribute-frame-spikes.sh's analysis: how much of a slow
# frame no CPU ran) on a made-up trace and frame log with a known answer. No display, no perf.
add_test(NAME frame_silences_analysis
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_frame_silences.sh ${KEYSCOPE_SOURCE_DIR}/scripts/frame-silences.awk)

# `keyscope info` end to end: runs the built executable.
keyscope_add_test(test_cmd_info
  SOURCES test_cmd_info.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cmd_info keyscope)

# Real motion capture from anywhere: the same motion written another way (equivalent Euler
# triples, wraps), glitches and fast kicks, and the second studio's clips when ../shared is there.
keyscope_add_test(test_real_data
  SOURCES test_real_data.cpp
  LIBS keyscope_motion keyscope_extract nlohmann_json::nlohmann_json)
add_dependencies(test_real_data keyscope)
