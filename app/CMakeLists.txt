# The analysis core (app/analysis): a clip loaded once, one run of a request, its JSON. The CLI
# commands and the viewer both run it.
add_subdirectory(analysis)
# A clip and its keys as a glTF 2.0 model (app/gltf), for `keyscope export`. No GL.
add_subdirectory(gltf)

# What the commands share: their options (CLI11) and the requests they describe, loading and
# writing files with messages on stderr, the one line a bad option prints (cli_errors.hpp).
add_library(keyscope_cli_support STATIC
  cli_common.cpp
  cli_errors.cpp
  extract_support.cpp
  huge_pages.cpp
  methods_support.cpp
)
target_include_directories(keyscope_cli_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(keyscope_cli_support PUBLIC keyscope_analysis keyscope_motion keyscope_extract CLI11::CLI11
  nlohmann_json::nlohmann_json PRIVATE keyscope_warnings)

# The viewer's state model: pure logic (no GL, no ImGui), shared by the window, `keyscope render`
# and the UI-state tests.
add_library(keyscope_viewer_state STATIC
  viewer/playback.cpp
  viewer/viewer_state.cpp
  viewer/key_export.cpp
  viewer/scene.cpp
  viewer/library_bridge.cpp
  viewer/method_comparison.cpp
  viewer/run_view.cpp
  viewer/weight_presets.cpp
  viewer/panel_pictures.cpp
  viewer/picture_inputs.cpp
  viewer/thread_priority.cpp
  viewer/core_sharing.cpp
)
target_include_directories(keyscope_viewer_state PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(keyscope_viewer_state PUBLIC keyscope_analysis keyscope_gltf keyscope_motion keyscope_extract
  keyscope_render_scene PRIVATE keyscope_warnings)

# What the host's partial redraws rest on, without GL: pixel boxes and their merging, the
# triangles of ImGui's draw lists, and which of them changed from one frame to the next (ImGui's
# draw data only), so that it builds and is tested without a GL context.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(keyscope_viewer_damage STATIC
  viewer/damage_boxes.cpp
  viewer/draw_triangles.cpp
  viewer/draw_damage.cpp
)
target_include_directories(keyscope_viewer_damage PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(keyscope_viewer_damage PUBLIC PkgConfig::IMGUI PRIVATE keyscope_warnings)

# Every panel as Dear ImGui code (no GL calls: the host draws ImGui's draw data).
add_library(keyscope_viewer_ui STATIC
  viewer/ui.cpp
  viewer/layout.cpp
  viewer/panel_common.cpp
  viewer/toolbar.cpp
  viewer/weights_panel.cpp
  viewer/method_panel.cpp
  viewer/threshold_panel.cpp
  viewer/analysis_panel.cpp
  viewer/reconstruction_panel.cpp
  viewer/timeline_panel.cpp
  viewer/status_bar.cpp
  viewer/viewport_panel.cpp
  viewer/dropped_files.cpp
)
target_link_libraries(keyscope_viewer_ui PUBLIC keyscope_viewer_state PkgConfig::IMGUI
  PRIVATE keyscope_warnings)

set(keyscope_viewer_commands)
if(TARGET keyscope_render)
  # Whole UI frames into the current GL context (window or OSMesa): panels + viewport, the panel
  # layer, the pictures' textures, ImGui's lists drawn cut to the damaged boxes.
  add_library(keyscope_viewer_gl STATIC
    viewer/viewer_host.cpp
    viewer/draw_cut.cpp
    viewer/panel_layer.cpp
    viewer/picture_texture.cpp
  )
  target_link_libraries(keyscope_viewer_gl PUBLIC keyscope_viewer_ui keyscope_viewer_damage keyscope_render
    PRIVATE nlohmann_json::nlohmann_json keyscope_warnings)
  set(keyscope_viewer_commands cmd_view.cpp cmd_render.cpp)

  # Line charts drawn offscreen with ImGui's draw lists (`keyscope compare --plot`). Text in
  # DejaVu Sans (fonts-dejavu-core) when found, else ImGui's built-in font.
  add_library(keyscope_plot STATIC plot.cpp)
  target_include_directories(keyscope_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(keyscope_plot PUBLIC keyscope_render PkgConfig::IMGUI PRIVATE keyscope_warnings)
  find_file(KEYSCOPE_PLOT_FONT DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu
    DOC "TrueType font of keyscope compare --plot (fonts-dejavu-core)")
  if(KEYSCOPE_PLOT_FONT)
    target_compile_definitions(keyscope_plot PRIVATE KEYSCOPE_PLOT_FONT="${KEYSCOPE_PLOT_FONT}")
  endif()
endif()

# The keyscope executable: the CLI, the window, the panels. Links every layer below it.
add_executable(keyscope
  main.cpp
  cmd_info.cpp
  cmd_extract.cpp
  cmd_compare.cpp
  cmd_table.cpp
  cmd_batch.cpp
  cmd_reduce.cpp
  cmd_export.cpp
  ${keyscope_viewer_commands}
)
target_link_libraries(keyscope PRIVATE keyscope_cli_support keyscope_gltf keyscope_viewer_state keyscope_motion keyscope_extract
  CLI11::CLI11 nlohmann_json::nlohmann_json keyscope_warnings)
if(TARGET keyscope_render)
  target_link_libraries(keyscope PRIVATE keyscope_viewer_gl keyscope_plot)
  target_compile_definitions(keyscope PRIVATE KEYSCOPE_HAS_VIEWER=1)
endif()
install(TARGETS keyscope RUNTIME DESTINATION bin)
