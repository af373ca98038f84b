# UI-state tests of the viewer: no pixels, no GL.
keyscope_add_test(test_viewer_state
  SOURCES test_playback.cpp test_viewer_state.cpp test_scene.cpp
  LIBS keyscope_viewer_ui)

# `keyscope extract`, `compare`, `table` end to end on the CMU clips (runs the built binary).
keyscope_add_test(test_cli_extract
  SOURCES test_cli_extract.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_extract keyscope)

# batch and reduce end to end (runs the built keyscope executable).
keyscope_add_test(test_cli_methods
  SOURCES test_cli_methods.cpp
  LIBS keyscope_motion nlohmann_json::nlohmann_json)
add_dependencies(test_cli_methods keyscope)
