#include "draw_triangles.hpp"

#include <cstring>

namespace keyscope::viewer {

namespace {

using Box = PixelBox;

std::uint64_t mix(std::uint64_t h, std::uint64_t word) {
  h ^= word;
  h *= 0x9e3779b97f4a7c15ULL;
  return h ^ (h >> 29);
}

// What decides a triangle's pixels besides its vertices: its command's texture and clip rectangle.
std::uint64_t command_seed(const ImDrawCmd& cmd) {
  std::uint32_t clip[4];
  static_assert(sizeof clip == sizeof cmd.ClipRect);
  std::memcpy(clip, &cmd.ClipRect, sizeof clip);
  std::uint64_t h = mix(0x243f6a8885a308d3ULL, static_cast<std::uint64_t>(reinterpret_cast<std::uintptr_t>(cmd.TextureId)));
  h = mix(h, (static_cast<std::uint64_t>(clip[0]) << 32) | clip[1]);
  return mix(h, (static_cast<std::uint64_t>(clip[2]) << 32) | clip[3]);
}

// A triangle's identity: its three vertices (position, uv, colour, in order) and its command's.
std::uint64_t triangle_hash(const ImDrawVert* const (&v)[3], std::uint64_t seed) {
  static_assert(sizeof(ImDrawVert) == 20, "ImDrawVert is pos, uv, col");
  std::uint64_t h = seed;
  for (const ImDrawVert* vertex : v) {
    std::uint32_t w[5];
    std::memcpy(w, vertex, sizeof w);
    h = mix(h, (static_cast<std::uint64_t>(w[0]) << 32) | w[1]);
    h = mix(h, (static_cast<std::uint64_t>(w[2]) << 32) | w[3]);
    h = mix(h, w[4]);
  }
  h ^= h >> 31;
  h *= 0xbf58476d1ce4e5b9ULL;
  return h ^ (h >> 27);
}

}  // namespace

ListTriangles collect_triangles(const ImDrawList& list, float scale, const Box& screen) {
  ListTriangles out;
  std::size_t elements = 0;
  for (const ImDrawCmd& cmd : list.CmdBuffer) elements += cmd.ElemCount;
  out.boxes.reserve(elements / 3);
  out.first_index.reserve(elements / 3);
  out.sorted.reserve(elements / 3);
  out.commands.reserve(static_cast<std::size_t>(list.CmdBuffer.Size));
  for (const ImDrawCmd& cmd : list.CmdBuffer) {
    ListTriangles::Command& range = out.commands.emplace_back();
    range.begin = range.end = static_cast<std::uint32_t>(out.boxes.size());
    if (cmd.UserCallback != nullptr) {
      out.has_callback = true;
      continue;
    }
    const Box scissor = backend_scissor(cmd.ClipRect, scale, screen.y1).intersect(screen);
    if (scissor.empty()) continue;
    const std::uint64_t seed = command_seed(cmd);
    for (unsigned i = cmd.IdxOffset; i + 3 <= cmd.IdxOffset + cmd.ElemCount; i += 3) {
      const ImDrawVert* v[3];
      if (!triangle_vertices(list, cmd, i, v)) continue;
      const Box box = triangle_box(v, scissor, scale);
      if (box.empty()) continue;
      out.sorted.emplace_back(triangle_hash(v, seed), static_cast<std::uint32_t>(out.boxes.size()));
      out.boxes.push_back(box);
      out.first_index.push_back(i);
      range.extent = range.extent.unite(box);
    }
    range.end = static_cast<std::uint32_t>(out.boxes.size());
    out.extent = out.extent.unite(range.extent);
  }
  std::sort(out.sorted.begin(), out.sorted.end());
  if (out.has_callback) out.extent = screen;
  return out;
}

}  // namespace keyscope::viewer
