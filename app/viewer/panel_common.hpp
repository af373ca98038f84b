#pragma once
// What the viewer's panels share (panels.hpp): the windows' flags and colours, the window
// helpers, the pictures' pixel rounding. Dear ImGui only, no GL.

#include <imgui.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>

#include "panel_pictures.hpp"
#include "picture_inputs.hpp"  // pixel_edge
#include "scene.hpp"
#include "ui.hpp"

namespace keyscope::viewer {

inline constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                                ImGuiWindowFlags_NoCollapse |
                                                ImGuiWindowFlags_NoSavedSettings |
                                                ImGuiWindowFlags_NoBringToFrontOnFocus;

// The panels with a picture draw their window's background themselves, around the picture, in
// the background list (under every window): under llvmpipe each full layer over the ~170,000
// pixels a weight change redraws costs about a millisecond, and the host copies the picture
// into its rectangle before ImGui's lists are drawn, so nothing of ImGui may lie under it.
inline constexpr ImGuiWindowFlags kPictureWindowFlags = ImGuiWindowFlags_NoBackground;

inline constexpr ImU32 kAccent = IM_COL32(66, 150, 250, 255);
inline constexpr ImU32 kAdded = IM_COL32(90, 220, 120, 255);
inline constexpr ImU32 kRemoved = IM_COL32(240, 80, 80, 255);
// Keys the user edited on the timeline (KeyEdits): pinned found keys, and keys added by hand.
inline constexpr ImU32 kPinnedKey = IM_COL32(255, 215, 64, 255);
inline constexpr ImU32 kHandAddedKey = IM_COL32(80, 200, 255, 255);
inline constexpr ImU32 kCursor = IM_COL32(255, 255, 255, 230);
inline constexpr ImU32 kErrorCurve = IM_COL32(250, 170, 60, 255);
inline constexpr ImU32 kTrack = IM_COL32(30, 32, 36, 255);
inline constexpr ImU32 kGridLine = IM_COL32(70, 74, 82, 255);
inline constexpr ImU32 kLabel = IM_COL32(170, 175, 185, 255);

inline ImU32 to_u32(const Rgba& c, float alpha_scale = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], c[3] * alpha_scale));
}

// ImGui's packed colour (IM_COL32: red in the low byte) as the timeline picture's bytes.
inline Rgba8 rgba8(ImU32 c) {
  return {static_cast<std::uint8_t>(c & 0xFF), static_cast<std::uint8_t>((c >> 8) & 0xFF),
          static_cast<std::uint8_t>((c >> 16) & 0xFF), static_cast<std::uint8_t>((c >> 24) & 0xFF)};
}

// Framebuffer pixels per ImGui unit (HiDPI); the panels' pictures are drawn in whole pixels.
inline float framebuffer_scale() {
  const float scale = ImGui::GetIO().DisplayFramebufferScale.x;
  return scale > 0 ? scale : 1.0f;
}

// Places a panel's picture for this frame with its top left corner at framebuffer pixel (left, top).
template <typename Picture>
void place_picture(Picture& picture, int left, int top) {
  picture.shown = true;
  picture.left = left;
  picture.top = top;
}

// A fixed panel window at `r` (the layout's), titled `title`; end it with ImGui::End().
void begin_panel(const char* title, const PixelRect& r, ImGuiWindowFlags extra = 0);

// The current window's background (below its title bar) but for the rectangle [hole_min,
// hole_max), whose edges lie on whole pixels: four rectangles around it that take each pixel once.
void add_background_around(const ImVec2& hole_min, const ImVec2& hole_max);

// ImGui leaves out the border of a window without background: drawn as ImGui does (unclipped by
// the window's inner rectangle).
void draw_window_border();

// Puts the next item, `width` wide, on the line of the last one when it still fits in the
// window's content region; else it starts the next line (a row of buttons wraps on a narrow panel).
void same_line_if_fits(float width);

// The width of a SmallButton labelled `label`.
float small_button_width(const char* label);

// A scrolling table of `height` pixels with a frozen header row of `columns`; false when ImGui
// skips it (then no EndTable).
bool begin_table(const char* id, std::initializer_list<const char*> columns, float height);

}  // namespace keyscope::viewer
