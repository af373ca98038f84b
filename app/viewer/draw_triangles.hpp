#pragma once
// The triangles of an ImGui draw list as ImGui's OpenGL3 backend rasterizes them: the scissor it
// sets for a command, each triangle's pixel box, and a list's triangles with their identities.
// The damage tracker (draw_damage.hpp: which triangles changed) and the cut drawing (draw_cut.hpp:
// which triangles reach a box) both look at triangles through this. No GL.

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "damage_boxes.hpp"

namespace keyscope::viewer {

// The pixels ImGui's OpenGL3 backend lets a command touch: it truncates the clip rectangle's
// corner and size to integers (in framebuffer pixels, GL's y from the bottom). Reproduced here so
// that a clip rectangle cut to a box touches exactly the pixels it touched before, inside the box.
inline PixelBox backend_scissor(const ImVec4& clip, float scale, int fb_height) {
  const float min_x = clip.x * scale, min_y = clip.y * scale, max_x = clip.z * scale, max_y = clip.w * scale;
  if (max_x <= min_x || max_y <= min_y) return {};
  const int x = static_cast<int>(min_x), w = static_cast<int>(max_x - min_x);
  const int gl_y = static_cast<int>(static_cast<float>(fb_height) - max_y), h = static_cast<int>(max_y - min_y);
  return {x, fb_height - gl_y - h, x + w, fb_height - gl_y};
}

// The three vertices of the triangle of `cmd` whose first index is `i`; false when an index is
// out of range (then the triangle is left out: the backend would not draw it sensibly either).
inline bool triangle_vertices(const ImDrawList& list, const ImDrawCmd& cmd, unsigned i, const ImDrawVert* (&v)[3]) {
  if (i + 2 >= static_cast<unsigned>(list.IdxBuffer.Size)) return false;
  for (unsigned k = 0; k < 3; ++k) {
    const unsigned at = cmd.VtxOffset + list.IdxBuffer[static_cast<int>(i + k)];
    if (at >= static_cast<unsigned>(list.VtxBuffer.Size)) return false;
    v[k] = &list.VtxBuffer[static_cast<int>(at)];
  }
  return true;
}

// The pixels a triangle can touch: its vertices' box with a pixel of room on each side, cut to
// what the backend's scissor lets through.
inline PixelBox triangle_box(const ImDrawVert* const (&v)[3], const PixelBox& scissor, float scale) {
  const float min_x = std::min({v[0]->pos.x, v[1]->pos.x, v[2]->pos.x});
  const float min_y = std::min({v[0]->pos.y, v[1]->pos.y, v[2]->pos.y});
  const float max_x = std::max({v[0]->pos.x, v[1]->pos.x, v[2]->pos.x});
  const float max_y = std::max({v[0]->pos.y, v[1]->pos.y, v[2]->pos.y});
  const PixelBox vertices{static_cast<int>(std::floor(min_x * scale)) - 1, static_cast<int>(std::floor(min_y * scale)) - 1,
                          static_cast<int>(std::ceil(max_x * scale)) + 1, static_cast<int>(std::ceil(max_y * scale)) + 1};
  return vertices.intersect(scissor);
}

// The triangles of one draw list that touch any pixel, in draw order.
struct ListTriangles {
  std::vector<PixelBox> boxes;
  std::vector<std::uint32_t> first_index;                       // per box: its triangle's first index
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sorted;  // (hash, index into boxes), sorted
  // Per command of the list (in CmdBuffer's order): its triangles' range of `boxes` and their
  // extent, so that drawing cut to boxes skips what reaches none without looking at vertices.
  struct Command {
    std::uint32_t begin = 0, end = 0;
    PixelBox extent;
  };
  std::vector<Command> commands;
  PixelBox extent;            // all of them
  bool has_callback = false;  // a user callback: pixels unknown
};

// The triangles of `list` that touch a pixel of `screen` (the framebuffer, top-left origin) at
// `scale` framebuffer pixels per ImGui unit. A list with a user callback has `screen` as extent.
ListTriangles collect_triangles(const ImDrawList& list, float scale, const PixelBox& screen);

}  // namespace keyscope::viewer
