#pragma once
// Which pixels of ImGui's picture change from one frame's draw data to the next, at triangle
// granularity: the host redraws only those (viewer_host.hpp). ImGui only, no GL.

#include <cstddef>
#include <memory>
#include <vector>

#include "damage_boxes.hpp"

struct ImDrawData;
struct ImDrawList;

namespace keyscope::viewer {

struct ListTriangles;

// Keeps the last frame's triangles per draw list (see draw_damage.cpp for how they compare).
class DrawDamageTracker {
 public:
  DrawDamageTracker();
  ~DrawDamageTracker();
  DrawDamageTracker(const DrawDamageTracker&) = delete;
  DrawDamageTracker& operator=(const DrawDamageTracker&) = delete;

  // The boxes (merged, not overlapping, inside the framebuffer) whose pixels differ between
  // the draw data of the last call and `data`, joined with `more_damage` (pixels that changed
  // by other means: the panels' pictures), and remembers `data` for the next call. The first
  // call, and the first after forget() or another size or scale, gives the whole framebuffer.
  // scale: framebuffer pixels per ImGui unit.
  std::vector<PixelBox> damage_boxes(const ImDrawData& data, float scale, int fb_width, int fb_height,
                                     const std::vector<PixelBox>& more_damage = {});
  void forget();

  // The triangles the last damage_boxes call found in `list`, when that call had this scale and
  // framebuffer height (else null): valid while that list is not changed. The cut drawing
  // (draw_cut.hpp) reuses them instead of looking at vertices again.
  const ListTriangles* known_triangles(const ImDrawList* list, float scale, int fb_height) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace keyscope::viewer
