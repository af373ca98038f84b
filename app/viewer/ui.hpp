#pragma once
// Every panel of the viewer as Dear ImGui code. It draws into whatever ImGui context and GL
// context are current, so the window (GLFW) and `keyscope render --view full` (OSMesa) run the
// very same code. The 3D viewport is a hole in the layout: draw_ui returns its rectangle and
// the host draws the Scene there before ImGui's draw data.

#include <string>
#include <vector>

#include "keyscope/render/camera.hpp"
#include "scene.hpp"
#include "panel_pictures.hpp"
#include "picture_inputs.hpp"
#include "viewer_state.hpp"

namespace keyscope::viewer {

// Rectangle in pixels, origin top-left (ImGui's convention).
struct PixelRect {
  float x = 0, y = 0, width = 0, height = 0;
};

// The fixed layout of the main window for a display size: a toolbar, the weights/method column
// on the left, the analysis column on the right, the timeline at the bottom, the viewport in the
// middle. Fixed (not user-dockable) so that a state always looks the same, on screen and in tests.
// From 1024x600 up every panel shows all its controls and whole labels (tests/app/
// test_viewer_layout.cpp): below kToolbarOneRowWidth the toolbar takes two rows, and the
// columns keep the width their tables need.
struct Layout {
  PixelRect toolbar, left, right, timeline, viewport, status;
  // The panels inside the two columns.
  PixelRect weights, method, threshold, clusters, reconstruction;
  int toolbar_rows = 1;  // 2: the export and the screenshot go on a second row
};
// The narrowest display whose toolbar fits one row (with room for a clip of 100,000 frames).
inline constexpr float kToolbarOneRowWidth = 1280.0f;
Layout compute_layout(float display_width, float display_height);

// TimelineGeometry (picture_inputs.hpp): where the last frame drew the timeline's track.

// The key whose marker is under x (the nearest within 6 units of its centre), -1 for none.
int key_marker_at(const TimelineGeometry& timeline, const base::KeySet& keys, float x);

// What the user arranged and keeps from one frame to the next (not the model's: ViewerState).
struct UiPreferences {
  std::string path_field;  // what the toolbar's path field holds
  // "Export keys" writes by this path's extension (key_export.hpp): .json, .gltf/.glb or .bvh;
  // a .bvh holds the key-frames alone, or with export_resample every frame reconstructed.
  std::string export_path = "keyframes.json";
  bool export_resample = false;
  std::string screenshot_path = "keyscope-screenshot.png";
  SceneOptions scene;
  render::OrbitCamera camera;  // the engine's: metres, radians
  bool follow_root = true;
  // The error budget's slider (applied when it is let go: the exact search takes longer than a
  // frame) and its unit.
  float budget_value = 2.0f;
  bool budget_degrees = false;
  int analysis_tab = 0;  // the analysis column's tab shown: 0 clusters, 1 the comparison of every method
  // Hides the extraction's wall time, the one value that differs between two runs of the same
  // state (the screenshot tests compare pixels).
  bool hide_timings = false;
};

// Requests from one frame to the next: set by a panel, the host or the code around them (a
// dropped file, a test), handled and cleared by the other side; and the answer to the last one.
struct UiRequests {
  bool path_field_replaced = false;  // set by open_clip: the field drops what is being typed
  bool frame_camera = true;          // frame the camera on the clip (a new clip, "frame skeleton")
  int select_analysis_tab = -1;      // select this tab on the next frame (tests, screenshots)
  bool want_screenshot = false;      // for the host, after the frame
  bool want_export = false;          // for the host, after the frame
  // The press on the timeline started on a key marker: it holds that key until released,
  // instead of scrubbing.
  bool timeline_key_grab = false;
  // The key marker this frame's click pinned or unpinned (before the panels drew, so that all of
  // them show the edit): the timeline seeks there and holds it. -1: none.
  int timeline_pinned_frame = -1;
  std::string message;  // the last action's outcome (export, screenshot), in the status line
  bool message_is_error = false;
};

// What the last frames drew or derived, kept so that a frame does not redo it: rebuilt when
// the extraction, the clip or the width it was made for changes.
struct UiCaches {
  TimelineGeometry timeline;  // as the last frame drew it (the mouse's hit tests use it)
  // The timeline's columns, one value per pixel column, and what they were made for.
  int timeline_extraction = -1;
  const void* timeline_clip = nullptr;
  float timeline_width = -1.0f;
  TimelineColumns timeline_columns;  // the error curve's and the cluster strip's
  // The threshold panel's dispersion curve, one value per pixel column, and what it was made for.
  std::vector<float> curve_columns;
  float curve_width = -1.0f;
  int curve_extraction = -1;
  // The timeline's data layer and the threshold panel's plot as pictures (the host draws them
  // where the panels placed them).
  TimelinePicture timeline_picture;
  ThresholdPicture threshold_picture;
  // The layouts this frame drew them in (draw_ui hands them to the state for its runs).
  PictureLayouts picture_layouts;
};

// View state that is not the model's, in three parts.
struct UiState {
  UiPreferences prefs;
  UiRequests requests;
  UiCaches caches;
};

// Applies the dark theme shared by every panel.
void apply_theme();

// Draws every panel for this frame and handles their input; returns the viewport rectangle.
PixelRect draw_ui(ViewerState& state, UiState& ui);

// Opens a file from the UI (the path field, a file dropped on the window): the path field shows
// it; on success the camera frames the new clip; on failure the current clip stays and the state
// keeps the reader's error for the status line. Returns whether it opened.
bool open_clip(ViewerState& state, UiState& ui, std::string path);

// Keeps the camera on the clip: frames it on a new clip, follows the root while asked to.
void update_camera(const ViewerState& state, UiState& ui, const PixelRect& viewport);

}  // namespace keyscope::viewer
