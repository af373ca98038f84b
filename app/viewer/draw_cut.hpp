#pragma once
// ImGui's draw data drawn cut to boxes of the framebuffer, in one call of ImGui's OpenGL3
// backend: how the host redraws only the damaged boxes of the panels (viewer_host.hpp).

#include <memory>
#include <vector>

#include "damage_boxes.hpp"

struct ImDrawData;

namespace keyscope::viewer {

class DrawDamageTracker;
struct CutScratch;

// Draws the lists of `data` into the bound framebuffer cut to `boxes` (which must not overlap),
// in one call of ImGui's OpenGL3 backend: each command once per box it reaches, its clip
// rectangle cut to that box. Inside the boxes the pixels are exactly a full draw's. `data` is
// given back unchanged.
void draw_imgui_cut(ImDrawData& data, const std::vector<PixelBox>& boxes, float scale, int fb_height);

// draw_imgui_cut frame after frame: keeps its work vectors from one call to the next (so it
// allocates nothing once they have grown), and takes the triangles' boxes a tracker found.
class CutDrawer {
 public:
  CutDrawer();
  ~CutDrawer();
  CutDrawer(const CutDrawer&) = delete;
  CutDrawer& operator=(const CutDrawer&) = delete;

  // draw_imgui_cut of `data`, which must be what `known`'s last damage_boxes call was given and
  // not changed since: it reuses the triangles' boxes that call found (lists and commands that
  // reach no box are skipped whole), so it looks at no vertex. The same pixels as draw_imgui_cut.
  void draw(ImDrawData& data, const std::vector<PixelBox>& boxes, float scale, int fb_height,
            const DrawDamageTracker& known);

 private:
  std::unique_ptr<CutScratch> scratch_;
};

}  // namespace keyscope::viewer
