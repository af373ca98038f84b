#pragma once
// A panel's picture (panel_pictures.hpp) in a texture of its own, which each frame gets the tiles
// whose revision it does not hold yet (all of them after a new size). The picture is opaque and
// the panel leaves its rectangle to it (ImGui draws nothing under it), so the host copies it
// into the framebuffer (a blit: no blending, no shading per pixel, under llvmpipe several times
// cheaper than a textured quad) before ImGui's lists are drawn over it, and keeps what the
// framebuffer shows of it: the next frame's damage is the tiles whose pixels changed since.

#include <cstdint>
#include <vector>

#include "damage_boxes.hpp"
#include "keyscope/render/gl.hpp"
#include "panel_pictures.hpp"

namespace keyscope::viewer {

class PictureTexture {
 public:
  // Needs a current GL context (as long as the texture lives).
  PictureTexture();
  ~PictureTexture();
  PictureTexture(const PictureTexture&) = delete;
  PictureTexture& operator=(const PictureTexture&) = delete;

  // Uploads the tiles whose revision the texture does not hold yet (all after a new size).
  void upload(const TiledPicture& tiles);
  // The boxes where the picture differs from what the framebuffer shows of it: its changed
  // tiles, or all of it and where it was when it moved, appeared or went. Appended to `out`.
  void damage(bool shown, const PixelBox& box, const TiledPicture& tiles, std::vector<PixelBox>& out) const;
  // The framebuffer now shows the picture's tiles as they are (or not at all), at `box`.
  void mark_drawn(bool shown, const PixelBox& box, const TiledPicture& tiles);
  // Copies the picture's pixels inside `boxes` into the bound draw framebuffer, the picture at `box`.
  void copy_into(const PixelBox& box, const std::vector<PixelBox>& boxes, int fb_height) const;

 private:
  GLuint name_ = 0;
  GLuint framebuffer_ = 0;  // the texture as a framebuffer to copy from
  int width_ = 0, height_ = 0;
  std::vector<std::int64_t> uploaded_;  // per tile: the revision the texture holds, -1 none
  // What the framebuffer shows of the picture: where, and each tile's revision.
  bool drawn_ = false;
  PixelBox drawn_box_;
  std::vector<std::int64_t> drawn_revision_;
};

// Where a panel placed its picture this frame (framebuffer pixels), and whether it shows one.
template <typename Input>
PixelBox picture_box(const CachedPicture<Input>& p) {
  return {p.left, p.top, p.left + p.tiles.picture.width, p.top + p.tiles.picture.height};
}

template <typename Input>
bool picture_shown(const CachedPicture<Input>& p) {
  return p.shown && !p.tiles.picture.rgba.empty();
}

}  // namespace keyscope::viewer
