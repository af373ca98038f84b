#pragma once
// The viewer's panels, one file each, as draw_ui (ui.cpp) calls them in order for a frame: each
// draws its window at the layout's rectangle and handles its own input. Dear ImGui only, no GL.

#include "ui.hpp"
#include "viewer_state.hpp"

namespace keyscope::viewer {

void draw_toolbar(ViewerState& state, UiState& ui, const PixelRect& r, int rows);     // toolbar.cpp
void draw_weights_panel(ViewerState& state, const PixelRect& r);                      // weights_panel.cpp
void draw_method_panel(ViewerState& state, UiState& ui, const PixelRect& r);          // method_panel.cpp
void draw_threshold_panel(const ViewerState& state, UiState& ui, const PixelRect& r); // threshold_panel.cpp
// The clusters and the comparison of every method, as tabs (analysis_panel.cpp).
void draw_analysis_panel(ViewerState& state, UiState& ui, const PixelRect& r);
void draw_reconstruction_panel(ViewerState& state, UiState& ui, const PixelRect& r);  // reconstruction_panel.cpp
void draw_timeline(ViewerState& state, UiState& ui, const PixelRect& r);              // timeline_panel.cpp
void draw_status(ViewerState& state, UiState& ui, const PixelRect& r);                // status_bar.cpp
// The viewport's own controls and the camera's mouse input over the scene (viewport_panel.cpp).
void handle_viewport_input(const ViewerState& state, UiState& ui, const PixelRect& r);

}  // namespace keyscope::viewer
