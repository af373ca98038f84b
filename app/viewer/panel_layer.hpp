#pragma once
// The panels change little from one frame to the next (while playing: the frame number, the
// timeline's cursor, one line of the reconstruction panel), but under Mesa's software renderer
// drawing all of them, blended and textured over 1280x720, is the most expensive part of a frame.
// So when the framebuffer does not keep its pixels (a swap), ImGui draws into this texture of
// the host's own, and each frame redraws there only the boxes whose triangles changed
// (DrawDamageTracker), in one draw of the lists cut to those boxes (CutDrawer). The framebuffer
// then gets this layer copied around the 3D viewport, and inside the viewport the lists drawn
// directly over the scene (the viewport's own controls, tooltips, the timeline cursor's part
// there). The result is the pixels a full redraw gives: each command touches exactly the pixels
// it did, in the same order.

#include <vector>

#include "damage_boxes.hpp"
#include "draw_cut.hpp"
#include "draw_damage.hpp"
#include "keyscope/render/gl.hpp"

namespace keyscope::viewer {

class PanelLayer {
 public:
  // Needs a current GL context (as long as the layer lives).
  PanelLayer() = default;
  ~PanelLayer();
  PanelLayer(const PanelLayer&) = delete;
  PanelLayer& operator=(const PanelLayer&) = delete;

  // (Re)makes the texture for a framebuffer size; returns true when its content is gone (then
  // the damage tracker starts over: its next boxes are the whole layer).
  bool ensure(int width, int height);
  // The layer as a framebuffer to draw into.
  GLuint framebuffer() const { return framebuffer_; }
  // Copies the layer's pixels inside `boxes` (top-left origin) to the same place of framebuffer
  // `target`, leaving `target` bound. No blending; the scissor test is turned off.
  void copy_into(GLuint target, const std::vector<PixelBox>& boxes) const;

  DrawDamageTracker damage;  // what changed in the layer since the last frame
  CutDrawer cut;             // draws the lists cut to the damaged boxes
  long long redrawn_pixels = 0;  // by the last frame

 private:
  GLuint framebuffer_ = 0;
  GLuint colour_ = 0;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace keyscope::viewer
