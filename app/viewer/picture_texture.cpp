#include "picture_texture.hpp"

#include <algorithm>
#include <cstddef>
#include <stdexcept>

namespace keyscope::viewer {

PictureTexture::PictureTexture() {
  glGenTextures(1, &name_);
  glBindTexture(GL_TEXTURE_2D, name_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &framebuffer_);
}

PictureTexture::~PictureTexture() {
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteTextures(1, &name_);
}

void PictureTexture::upload(const TiledPicture& tiles) {
  const RgbaPicture& picture = tiles.picture;
  if (picture.width <= 0 || picture.height <= 0) return;
  glBindTexture(GL_TEXTURE_2D, name_);
  if (picture.width != width_ || picture.height != height_) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, picture.width, picture.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    width_ = picture.width;
    height_ = picture.height;
    uploaded_.assign(static_cast<std::size_t>(tiles.tile_count()), -1);
    GLint previous = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, name_, 0);
    const GLenum status = glCheckFramebufferStatus(GL_READ_FRAMEBUFFER);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous));
    if (status != GL_FRAMEBUFFER_COMPLETE) throw std::runtime_error("viewer: a panel picture's framebuffer is incomplete");
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, picture.width);
  for (int tile = 0; tile < tiles.tile_count(); ++tile) {
    const auto revision = static_cast<std::int64_t>(tiles.tile_revision[static_cast<std::size_t>(tile)]);
    if (uploaded_[static_cast<std::size_t>(tile)] == revision) continue;
    const int x0 = tile * TiledPicture::kTileWidth;
    const int w = std::min(TiledPicture::kTileWidth, picture.width - x0);
    glTexSubImage2D(GL_TEXTURE_2D, 0, x0, 0, w, picture.height, GL_RGBA, GL_UNSIGNED_BYTE,
                    picture.rgba.data() + static_cast<std::size_t>(x0) * 4);
    uploaded_[static_cast<std::size_t>(tile)] = revision;
  }
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void PictureTexture::damage(bool shown, const PixelBox& box, const TiledPicture& tiles,
                            std::vector<PixelBox>& out) const {
  if (!shown || drawn_revision_.size() != tiles.tile_revision.size() || !(box == drawn_box_) || !drawn_) {
    if (drawn_) out.push_back(drawn_box_);
    if (shown) out.push_back(box);
    return;
  }
  for (int tile = 0; tile < tiles.tile_count(); ++tile)
    if (drawn_revision_[static_cast<std::size_t>(tile)] != tiles.tile_revision[static_cast<std::size_t>(tile)])
      out.push_back({box.x0 + tile * TiledPicture::kTileWidth, box.y0,
                     std::min(box.x0 + (tile + 1) * TiledPicture::kTileWidth, box.x1), box.y1});
}

void PictureTexture::mark_drawn(bool shown, const PixelBox& box, const TiledPicture& tiles) {
  drawn_ = shown;
  drawn_box_ = box;
  drawn_revision_.assign(tiles.tile_revision.begin(), tiles.tile_revision.end());
}

void PictureTexture::copy_into(const PixelBox& box, const std::vector<PixelBox>& boxes, int fb_height) const {
  if (width_ != box.x1 - box.x0 || height_ != box.y1 - box.y0) return;
  GLint previous = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  for (const PixelBox& b : boxes) {
    const PixelBox cut = b.intersect(box);
    if (cut.empty()) continue;
    // The texture's rows are the picture's top first; the framebuffer's from the bottom: flipped.
    glBlitFramebuffer(cut.x0 - box.x0, cut.y0 - box.y0, cut.x1 - box.x0, cut.y1 - box.y0, cut.x0, fb_height - cut.y0,
                      cut.x1, fb_height - cut.y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous));
}

}  // namespace keyscope::viewer
