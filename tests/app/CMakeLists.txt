# UI-state tests of the viewer: no pixels, no GL.
keyscope_add_test(test_viewer_state
  SOURCES test_playback.cpp test_viewer_state.cpp test_scene.cpp
  LIBS keyscope_viewer_ui)
