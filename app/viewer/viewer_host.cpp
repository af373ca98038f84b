#include "viewer_host.hpp"

#include <imgui.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "keyscope/io/atomic_file.hpp"
#include "keyscope/render/camera.hpp"
#include "keyscope/render/gl.hpp"
#include "keyscope/render/imgui_backend.hpp"
#include "keyscope/render/skeleton_renderer.hpp"
#include "scene.hpp"

namespace keyscope::viewer {

PixelBox PixelBox::intersect(const PixelBox& o) const {
  return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
}

PixelBox PixelBox::unite(const PixelBox& o) const {
  if (empty()) return o;
  if (o.empty()) return *this;
  return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
}

namespace {

using Box = PixelBox;

// Two boxes are joined when their union is at most this many pixels more than both together: a
// box of its own costs a clear and a draw call per command it reaches, which under llvmpipe is
// about what drawing some hundreds more pixels of panel costs.
constexpr long long kNearSlack = 512;
// Neighbouring triangles (in draw order) that appeared or went are first taken as one box while
// that wastes at most this many pixels: a glyph's two triangles, a line of text, a curve's steps.
constexpr long long kRunSlack = 64;
// At most this many damage boxes are drawn (more are joined, cheapest first).
constexpr std::size_t kMaxDamageBoxes = 32;
// Above this many boxes, joining runs in their order first (pairwise joining is quadratic).
constexpr std::size_t kPairwiseLimit = 256;
// The strips strip_cover cuts the damage into: the narrowest first, then twice as wide.
constexpr int kFirstStrip = 32;
constexpr int kLastStrip = 512;
// A command's copy for a box draws the runs of its triangles that reach the box; runs closer
// than this many triangles are drawn as one (a draw call costs more than a few clipped triangles).
constexpr unsigned kRunGap = 128;

// The pixels ImGui's OpenGL3 backend lets a command touch: it truncates the clip rectangle's
// corner and size to integers (in framebuffer pixels, GL's y from the bottom). Reproduced here so
// that a clip rectangle cut to a box touches exactly the pixels it touched before, inside the box.
Box backend_scissor(const ImVec4& clip, float scale, int fb_height) {
  const float min_x = clip.x * scale, min_y = clip.y * scale, max_x = clip.z * scale, max_y = clip.w * scale;
  if (max_x <= min_x || max_y <= min_y) return {};
  const int x = static_cast<int>(min_x), w = static_cast<int>(max_x - min_x);
  const int gl_y = static_cast<int>(static_cast<float>(fb_height) - max_y), h = static_cast<int>(max_y - min_y);
  return {x, fb_height - gl_y - h, x + w, fb_height - gl_y};
}

ImVec4 clip_of_box(const Box& box, float scale) {
  return ImVec4(static_cast<float>(box.x0) / scale, static_cast<float>(box.y0) / scale,
                static_cast<float>(box.x1) / scale, static_cast<float>(box.y1) / scale);
}

std::size_t hash_bytes(const void* data, std::size_t size, std::size_t seed) {
  const std::size_t h = std::hash<std::string_view>{}(std::string_view(static_cast<const char*>(data), size));
  return seed ^ (h + 0x9e3779b97f4a7c15ULL + (seed << 6) + (seed >> 2));
}

// A whole list's vertices, indices and commands: equal hashes, nothing of the list changed.
std::size_t hash_list(const ImDrawList& list) {
  std::size_t h = hash_bytes(list.VtxBuffer.Data, static_cast<std::size_t>(list.VtxBuffer.Size) * sizeof(ImDrawVert), 1);
  h = hash_bytes(list.IdxBuffer.Data, static_cast<std::size_t>(list.IdxBuffer.Size) * sizeof(ImDrawIdx), h);
  for (const ImDrawCmd& cmd : list.CmdBuffer) {
    const std::size_t fields[] = {
        static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(cmd.TextureId)), cmd.VtxOffset, cmd.IdxOffset,
        cmd.ElemCount, static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(cmd.UserCallback))};
    h = hash_bytes(fields, sizeof fields, h);
    h = hash_bytes(&cmd.ClipRect, sizeof cmd.ClipRect, h);
  }
  return h;
}

// The three vertices of the triangle of `cmd` whose first index is `i`; false when an index is
// out of range (then the triangle is left out: the backend would not draw it sensibly either).
bool triangle_vertices(const ImDrawList& list, const ImDrawCmd& cmd, unsigned i, const ImDrawVert* (&v)[3]) {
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
Box triangle_box(const ImDrawVert* const (&v)[3], const Box& scissor, float scale) {
  const float min_x = std::min({v[0]->pos.x, v[1]->pos.x, v[2]->pos.x});
  const float min_y = std::min({v[0]->pos.y, v[1]->pos.y, v[2]->pos.y});
  const float max_x = std::max({v[0]->pos.x, v[1]->pos.x, v[2]->pos.x});
  const float max_y = std::max({v[0]->pos.y, v[1]->pos.y, v[2]->pos.y});
  const Box vertices{static_cast<int>(std::floor(min_x * scale)) - 1, static_cast<int>(std::floor(min_y * scale)) - 1,
                     static_cast<int>(std::ceil(max_x * scale)) + 1, static_cast<int>(std::ceil(max_y * scale)) + 1};
  return vertices.intersect(scissor);
}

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

// The triangles of one draw list that touch any pixel, in draw order.
struct ListTriangles {
  std::vector<Box> boxes;
  std::vector<std::uint32_t> first_index;                       // per box: its triangle's first index
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sorted;  // (hash, index into boxes), sorted
  // Per command of the list (in CmdBuffer's order): its triangles' range of `boxes` and their
  // extent, so that drawing cut to boxes skips what reaches none without looking at vertices.
  struct Command {
    std::uint32_t begin = 0, end = 0;
    Box extent;
  };
  std::vector<Command> commands;
  Box extent;                  // all of them
  bool has_callback = false;   // a user callback: pixels unknown
};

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

// The vectors cut_draw works in, kept from one frame to the next so that it allocates nothing
// once they have grown (ImVector's resize(0) keeps its memory, clear() would not).
struct CutScratch {
  struct Run {
    unsigned first = 0, end = 0;  // the command's indices [first, end), whole triangles
  };
  std::vector<std::vector<Run>> runs;  // per box
  std::vector<std::size_t> reached;
  std::vector<Box> cuts;
  std::vector<ImDrawList*> touched;
  std::vector<ImVector<ImDrawCmd>> cut_commands;  // per list
  std::vector<std::size_t> swapped;
};

// Joins boxes that come one after the other (neighbouring triangles: a line of text, a curve)
// while their union wastes little; the rest goes to `out`.
struct RunJoiner {
  std::vector<Box>& out;
  long long slack;
  Box run;
  void add(const Box& box) {
    if (box.empty()) return;
    const Box both = run.unite(box);
    if (run.empty() || both.area() <= run.area() + box.area() + slack) {
      run = both;
    } else {
      out.push_back(run);
      run = box;
    }
  }
  void flush() {
    if (!run.empty()) out.push_back(run);
    run = {};
  }
};

// Joins two boxes into their union while `may_join(boxes, i, j)` allows some pair, until none does.
template <typename MayJoin>
void join_while(std::vector<Box>& boxes, MayJoin may_join) {
  for (bool joined = true; joined;) {
    joined = false;
    for (std::size_t i = 0; i < boxes.size(); ++i)
      for (std::size_t j = i + 1; j < boxes.size();) {
        if (may_join(boxes, i, j)) {
          boxes[i] = boxes[i].unite(boxes[j]);
          boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(j));
          joined = true;
          j = i + 1;  // the grown box may reach ones it did not
        } else {
          ++j;
        }
      }
  }
}

// Joins every two boxes that overlap or whose union costs at most `slack` more pixels.
void join_pairs(std::vector<Box>& boxes, long long slack) {
  join_while(boxes, [slack](const std::vector<Box>& b, std::size_t i, std::size_t j) {
    return b[i].overlaps(b[j]) || b[i].unite(b[j]).area() - b[i].area() - b[j].area() <= slack;
  });
}

// Disjoint boxes that cover `boxes`: the bounding box of everything cut into vertical strips
// `strip` pixels wide, and in each strip the runs of rows the boxes reach there (runs less than
// slack / strip rows apart joined), each as wide as what reaches it. Unlike joining overlapping
// boxes into their union, a long thin damage (a curve, a row of markers) stays thin.
std::vector<Box> strip_cover(const std::vector<Box>& boxes, int strip, long long slack) {
  Box bound;
  for (const Box& b : boxes) bound = bound.unite(b);
  const long long gap = slack / strip;
  std::vector<Box> out, pieces;
  for (int sx = bound.x0; sx < bound.x1; sx += strip) {
    const Box column{sx, bound.y0, std::min(sx + strip, bound.x1), bound.y1};
    pieces.clear();
    for (const Box& b : boxes)
      if (const Box piece = b.intersect(column); !piece.empty()) pieces.push_back(piece);
    std::sort(pieces.begin(), pieces.end(), [](const Box& a, const Box& b) { return a.y0 < b.y0 || (a.y0 == b.y0 && a.x0 < b.x0); });
    Box run;
    for (const Box& piece : pieces) {
      if (!run.empty() && piece.y0 > run.y1 + gap) {
        out.push_back(run);
        run = {};
      }
      run = run.unite(piece);
    }
    if (!run.empty()) out.push_back(run);
  }
  return out;
}

// Joins two disjoint boxes whose union costs at most `slack` more pixels and overlaps no third
// box, until none are left that could: the boxes stay disjoint.
void join_disjoint(std::vector<Box>& boxes, long long slack) {
  join_while(boxes, [slack](const std::vector<Box>& b, std::size_t i, std::size_t j) {
    const Box both = b[i].unite(b[j]);
    if (both.area() - b[i].area() - b[j].area() > slack) return false;
    for (std::size_t k = 0; k < b.size(); ++k)
      if (k != i && k != j && both.overlaps(b[k])) return false;
    return true;
  });
}

}  // namespace

std::vector<PixelBox> merge_damage_boxes(std::vector<PixelBox> boxes, std::size_t max_boxes) {
  max_boxes = std::max<std::size_t>(max_boxes, 1);
  boxes.erase(std::remove_if(boxes.begin(), boxes.end(), [](const Box& b) { return b.empty(); }), boxes.end());
  long long slack = kNearSlack;
  while (boxes.size() > kPairwiseLimit) {
    std::vector<Box> joined;
    RunJoiner runs{joined, slack, {}};
    for (const Box& box : boxes) runs.add(box);
    runs.flush();
    boxes = std::move(joined);
    slack = std::max<long long>(slack * 4, 256);
  }
  // Thin strips first, wider ones while that gives too many boxes.
  for (int strip = kFirstStrip; strip <= kLastStrip; strip *= 2) {
    std::vector<Box> cover = strip_cover(boxes, strip, kNearSlack);
    if (cover.size() > kPairwiseLimit) continue;  // join_disjoint is cubic: wider strips first
    join_disjoint(cover, kNearSlack);
    if (cover.size() <= max_boxes) return cover;
  }
  // Still too many: overlapping boxes joined into their union, the cheapest joins first.
  for (;;) {
    join_pairs(boxes, slack);
    if (boxes.size() <= max_boxes) return boxes;
    slack = std::max<long long>(slack * 4, 256);  // too many: join the cheapest ones next
  }
}

// Triangle-level damage. A list whose hash did not change is left alone. For one that changed,
// its triangles are compared with last frame's as multisets (sorted hashes, walked together): a
// triangle found in both draws the same pixels, and the damage is the boxes of the triangles that
// appeared or went. A list that appeared or went, and one whose place among the lists moved (a
// window raised over another), damages its whole extent, old and new.
//
// The one assumption: within a list, two unchanged triangles that overlap never swap their order
// unless some triangle changes too (then the pixels they share would blend in another order with
// nothing damaged there). It holds for ImGui because a window's list is rebuilt every frame by
// running the same widget code in the same order: a triangle's place follows from the code path
// that emits it, and the only way two of them trade places is another path (another branch,
// another table channel order, a child window submitted elsewhere), which changes the commands
// the triangles are in (clip rectangle, texture) or the widgets' colours and positions, so
// triangles appear and go where the swap is. Besides, two different triangles could hash alike
// (64 bits: about 1e-10 per frame at 1e5 triangles); the cached picture would then keep a stale
// triangle until its box is redrawn.
struct DrawDamageTracker::State {
  struct List {
    std::size_t hash = 0;
    ListTriangles triangles;
  };
  std::unordered_map<const ImDrawList*, List> lists;  // lookups only: order never matters
  std::vector<const ImDrawList*> order;               // last frame's lists, in draw order
  int width = 0, height = 0;
  float scale = 0.0f;
  bool valid = false;
  CutScratch scratch;  // draw_cut's, kept between frames
};

DrawDamageTracker::DrawDamageTracker() : state_(std::make_unique<State>()) {}
DrawDamageTracker::~DrawDamageTracker() = default;

void DrawDamageTracker::forget() { *state_ = State{}; }

std::vector<PixelBox> DrawDamageTracker::damage_boxes(const ImDrawData& data, float scale, int fb_width, int fb_height,
                                                      const std::vector<PixelBox>& more_damage) {
  State& st = *state_;
  const Box screen{0, 0, fb_width, fb_height};
  const bool whole = !st.valid || st.width != fb_width || st.height != fb_height || st.scale != scale;
  std::vector<const ImDrawList*> order;
  order.reserve(static_cast<std::size_t>(std::max(data.CmdListsCount, 0)));
  for (int n = 0; n < data.CmdListsCount; ++n) order.push_back(data.CmdLists[n]);

  std::vector<Box> damage;
  std::unordered_map<const ImDrawList*, State::List> now;
  now.reserve(order.size());
  std::vector<const ImDrawList*> moved;  // kept lists whose place among the kept ones changed
  if (!whole) {
    // Lists that went, and lists whose place among the ones kept moved (their old extents now,
    // their new ones below).
    std::vector<const ImDrawList*> kept_before, kept_now;
    for (const ImDrawList* l : st.order) {
      if (std::find(order.begin(), order.end(), l) != order.end()) {
        kept_before.push_back(l);
      } else {
        damage.push_back(st.lists.at(l).triangles.extent);
      }
    }
    for (const ImDrawList* l : order)
      if (st.lists.count(l) != 0) kept_now.push_back(l);
    for (std::size_t i = 0; i < kept_now.size() && i < kept_before.size(); ++i)
      if (kept_now[i] != kept_before[i]) {
        moved.push_back(kept_now[i]);
        damage.push_back(st.lists.at(kept_now[i]).triangles.extent);
      }
  }
  for (const ImDrawList* list : order) {
    if (list == nullptr || now.count(list) != 0) continue;
    const std::size_t hash = hash_list(*list);
    const auto before = whole ? st.lists.end() : st.lists.find(list);
    if (before != st.lists.end() && before->second.hash == hash) {
      now.emplace(list, std::move(before->second));
      continue;
    }
    State::List fresh{hash, collect_triangles(*list, scale, screen)};
    if (!whole) {
      if (before == st.lists.end()) {
        damage.push_back(fresh.triangles.extent);
      } else if (fresh.triangles.has_callback || before->second.triangles.has_callback) {
        damage.push_back(before->second.triangles.extent);
        damage.push_back(fresh.triangles.extent);
      } else {
        // The multiset difference of the two frames' triangles, in draw order for RunJoiner.
        const ListTriangles& old_tris = before->second.triangles;
        const ListTriangles& new_tris = fresh.triangles;
        std::vector<char> old_gone(old_tris.boxes.size(), 1), new_appeared(new_tris.boxes.size(), 1);
        for (std::size_t a = 0, b = 0; a < old_tris.sorted.size() && b < new_tris.sorted.size();) {
          if (old_tris.sorted[a].first < new_tris.sorted[b].first) {
            ++a;
          } else if (new_tris.sorted[b].first < old_tris.sorted[a].first) {
            ++b;
          } else {
            old_gone[old_tris.sorted[a++].second] = 0;
            new_appeared[new_tris.sorted[b++].second] = 0;
          }
        }
        RunJoiner runs{damage, kRunSlack, {}};
        for (std::size_t t = 0; t < old_tris.boxes.size(); ++t)
          if (old_gone[t] != 0) runs.add(old_tris.boxes[t]);
        runs.flush();
        for (std::size_t t = 0; t < new_tris.boxes.size(); ++t)
          if (new_appeared[t] != 0) runs.add(new_tris.boxes[t]);
        runs.flush();
      }
    }
    now.emplace(list, std::move(fresh));
  }
  for (const ImDrawList* l : moved) damage.push_back(now.at(l).triangles.extent);
  st.lists = std::move(now);
  st.order = std::move(order);
  st.width = fb_width;
  st.height = fb_height;
  st.scale = scale;
  st.valid = true;
  if (whole) return screen.empty() ? std::vector<Box>{} : std::vector<Box>{screen};
  damage.insert(damage.end(), more_damage.begin(), more_damage.end());
  for (Box& box : damage) box = box.intersect(screen);
  return merge_damage_boxes(std::move(damage), kMaxDamageBoxes);
}

namespace {

// Adds the triangle whose first index is `i` to the runs of a box (neighbours kRunGap apart joined).
void add_to_runs(std::vector<CutScratch::Run>& runs, unsigned i) {
  if (!runs.empty() && i - runs.back().end <= 3 * kRunGap) {
    runs.back().end = i + 3;
  } else {
    runs.push_back({i, i + 3});
  }
}

// draw_imgui_cut's work. kept(n): the triangles of data.CmdLists[n] collect_triangles found for
// this scale and height (then no vertex is looked at: a command whose extent reaches no box is
// skipped whole, and only its triangles' boxes are compared), or null (each triangle's box is
// computed here). Either way a box's copy of a command draws every triangle that can touch a
// pixel of the box, in order, so the pixels inside the box are the same.
template <typename Kept>
void cut_draw(ImDrawData& data, const std::vector<PixelBox>& boxes, float scale, int fb_height, Kept&& kept, CutScratch& s) {
  if (boxes.empty() || data.CmdListsCount <= 0) return;
  s.runs.resize(boxes.size());
  s.cuts.resize(boxes.size());
  s.touched.clear();
  s.swapped.clear();
  if (s.cut_commands.size() < static_cast<std::size_t>(data.CmdListsCount)) s.cut_commands.resize(static_cast<std::size_t>(data.CmdListsCount));
  for (int n = 0; n < data.CmdListsCount; ++n) {
    ImDrawList* list = data.CmdLists[n];
    ImVector<ImDrawCmd>& commands = s.cut_commands[static_cast<std::size_t>(n)];
    commands.resize(0);
    const ListTriangles* triangles = kept(n);
    if (triangles != nullptr && triangles->commands.size() != static_cast<std::size_t>(list->CmdBuffer.Size)) triangles = nullptr;
    if (triangles != nullptr && !triangles->has_callback) {
      bool reaches = false;  // a list whose triangles reach no box is left out at once
      for (const Box& box : boxes) reaches = reaches || triangles->extent.overlaps(box);
      if (!reaches) continue;
    }
    bool draws = false;
    for (int c = 0; c < list->CmdBuffer.Size; ++c) {
      const ImDrawCmd& cmd = list->CmdBuffer[c];
      if (cmd.UserCallback != nullptr) {
        commands.push_back(cmd);  // state changes (ImDrawCallback_ResetRenderState) keep their place
        continue;
      }
      const ListTriangles::Command* range = triangles != nullptr ? &triangles->commands[static_cast<std::size_t>(c)] : nullptr;
      const Box scissor = backend_scissor(cmd.ClipRect, scale, fb_height);
      s.reached.clear();
      for (std::size_t k = 0; k < boxes.size(); ++k) {
        s.cuts[k] = scissor.intersect(boxes[k]);
        if (!s.cuts[k].empty() && (range == nullptr || range->extent.overlaps(s.cuts[k]))) {
          s.reached.push_back(k);
          s.runs[k].clear();
        }
      }
      if (s.reached.empty()) continue;
      // Only the triangles that reach a box are drawn for it (a command none of whose triangles
      // does is left out), so the software renderer does not transform the rest once per box.
      if (range != nullptr) {
        for (std::uint32_t j = range->begin; j < range->end; ++j) {
          const Box& box = triangles->boxes[j];
          for (const std::size_t k : s.reached)
            if (box.overlaps(s.cuts[k])) add_to_runs(s.runs[k], triangles->first_index[j]);
        }
      } else {
        for (unsigned i = cmd.IdxOffset; i + 3 <= cmd.IdxOffset + cmd.ElemCount; i += 3) {
          const ImDrawVert* v[3];
          if (!triangle_vertices(*list, cmd, i, v)) continue;
          const Box box = triangle_box(v, scissor, scale);
          for (const std::size_t k : s.reached)
            if (box.overlaps(s.cuts[k])) add_to_runs(s.runs[k], i);
        }
      }
      for (const std::size_t k : s.reached)
        for (const CutScratch::Run& run : s.runs[k]) {
          ImDrawCmd copy = cmd;
          copy.IdxOffset = run.first;
          copy.ElemCount = run.end - run.first;
          copy.ClipRect = clip_of_box(s.cuts[k], scale);
          commands.push_back(copy);
          draws = true;
        }
    }
    if (draws) s.touched.push_back(list);
  }
  if (s.touched.empty()) return;
  // The lists hold the cut commands while the backend draws them, then their own again.
  for (int n = 0; n < data.CmdListsCount; ++n)
    if (std::find(s.touched.begin(), s.touched.end(), data.CmdLists[n]) != s.touched.end()) {
      data.CmdLists[n]->CmdBuffer.swap(s.cut_commands[static_cast<std::size_t>(n)]);
      s.swapped.push_back(static_cast<std::size_t>(n));
    }
  ImDrawData cut = data;
  cut.CmdLists = s.touched.data();
  cut.CmdListsCount = static_cast<int>(s.touched.size());
  ImGui_ImplOpenGL3_RenderDrawData(&cut);
  for (const std::size_t n : s.swapped) data.CmdLists[n]->CmdBuffer.swap(s.cut_commands[n]);
}

}  // namespace

void draw_imgui_cut(ImDrawData& data, const std::vector<PixelBox>& boxes, float scale, int fb_height) {
  CutScratch scratch;
  cut_draw(data, boxes, scale, fb_height, [](int) -> const ListTriangles* { return nullptr; }, scratch);
}

void DrawDamageTracker::draw_cut(ImDrawData& data, const std::vector<PixelBox>& boxes, float scale, int fb_height) {
  State& st = *state_;
  const bool current = st.valid && st.scale == scale && st.height == fb_height;
  const auto kept = [&](int n) -> const ListTriangles* {
    if (!current) return nullptr;
    const auto found = st.lists.find(data.CmdLists[n]);
    return found == st.lists.end() ? nullptr : &found->second.triangles;
  };
  cut_draw(data, boxes, scale, fb_height, kept, st.scratch);
}

// The panels change little from one frame to the next (while playing: the frame number, the
// timeline's cursor, one line of the reconstruction panel), but under Mesa's software renderer
// drawing all of them, blended and textured over 1280x720, is the most expensive part of a frame.
// So ImGui draws into a texture of the host's own, and each frame redraws there only the boxes
// whose triangles changed (DrawDamageTracker), in one draw of the lists cut to those boxes
// (draw_imgui_cut). The framebuffer then gets that layer copied around the 3D viewport, and
// inside the viewport the lists drawn directly over the scene (the viewport's own controls,
// tooltips, the timeline cursor's part there). The result is the pixels a full redraw gives:
// each command touches exactly the pixels it did, in the same order.
struct ViewerHost::UiLayer {
  GLuint framebuffer = 0;
  GLuint colour = 0;
  int width = 0;
  int height = 0;
  DrawDamageTracker damage;
  long long redrawn_pixels = 0;

  ~UiLayer() {
    if (colour != 0) glDeleteTextures(1, &colour);
    if (framebuffer != 0) glDeleteFramebuffers(1, &framebuffer);
  }

  // (Re)makes the texture for a framebuffer size; returns true when its content is gone.
  bool ensure(int w, int h) {
    if (framebuffer != 0 && w == width && h == height) return false;
    if (colour != 0) glDeleteTextures(1, &colour);
    if (framebuffer == 0) glGenFramebuffers(1, &framebuffer);
    glGenTextures(1, &colour);
    glBindTexture(GL_TEXTURE_2D, colour);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour, 0);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    if (status != GL_FRAMEBUFFER_COMPLETE) throw std::runtime_error("viewer: the panel layer's framebuffer is incomplete");
    width = w;
    height = h;
    damage.forget();
    return true;
  }
};

// A panel's picture (panel_pictures.hpp) in a texture of its own, which each frame gets the tiles
// whose revision it does not hold yet (all of them after a new size). The picture is opaque and
// the panel leaves its rectangle to it (ImGui draws nothing under it), so the host copies it
// into the framebuffer (a blit: no blending, no shading per pixel, under llvmpipe several times
// cheaper than a textured quad) before ImGui's lists are drawn over it, and keeps what the
// framebuffer shows of it: the next frame's damage is the tiles whose pixels changed since.
struct ViewerHost::PictureTexture {
  GLuint name = 0;
  GLuint framebuffer = 0;  // the texture as a framebuffer to copy from
  int width = 0, height = 0;
  std::vector<std::int64_t> uploaded;  // per tile: the revision the texture holds, -1 none
  // What the framebuffer shows of the picture: where, and each tile's revision.
  bool drawn = false;
  Box drawn_box;
  std::vector<std::int64_t> drawn_revision;

  PictureTexture() {
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenFramebuffers(1, &framebuffer);
  }
  ~PictureTexture() {
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteTextures(1, &name);
  }
  PictureTexture(const PictureTexture&) = delete;
  PictureTexture& operator=(const PictureTexture&) = delete;

  void upload(const TiledPicture& tiles) {
    const RgbaPicture& picture = tiles.picture;
    if (picture.width <= 0 || picture.height <= 0) return;
    glBindTexture(GL_TEXTURE_2D, name);
    if (picture.width != width || picture.height != height) {
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, picture.width, picture.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      width = picture.width;
      height = picture.height;
      uploaded.assign(static_cast<std::size_t>(tiles.tile_count()), -1);
      GLint previous = 0;
      glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
      glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
      glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, name, 0);
      const GLenum status = glCheckFramebufferStatus(GL_READ_FRAMEBUFFER);
      glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous));
      if (status != GL_FRAMEBUFFER_COMPLETE) throw std::runtime_error("viewer: a panel picture's framebuffer is incomplete");
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, picture.width);
    for (int tile = 0; tile < tiles.tile_count(); ++tile) {
      const auto revision = static_cast<std::int64_t>(tiles.tile_revision[static_cast<std::size_t>(tile)]);
      if (uploaded[static_cast<std::size_t>(tile)] == revision) continue;
      const int x0 = tile * TiledPicture::kTileWidth;
      const int w = std::min(TiledPicture::kTileWidth, picture.width - x0);
      glTexSubImage2D(GL_TEXTURE_2D, 0, x0, 0, w, picture.height, GL_RGBA, GL_UNSIGNED_BYTE,
                      picture.rgba.data() + static_cast<std::size_t>(x0) * 4);
      uploaded[static_cast<std::size_t>(tile)] = revision;
    }
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
  }

  // The boxes where the picture differs from what the framebuffer shows of it: its changed
  // tiles, or all of it and where it was when it moved, appeared or went.
  void damage(bool shown, const Box& box, const TiledPicture& tiles, std::vector<Box>& out) const {
    if (!shown || drawn_revision.size() != tiles.tile_revision.size() || !(box == drawn_box) || !drawn) {
      if (drawn) out.push_back(drawn_box);
      if (shown) out.push_back(box);
      return;
    }
    for (int tile = 0; tile < tiles.tile_count(); ++tile)
      if (drawn_revision[static_cast<std::size_t>(tile)] != tiles.tile_revision[static_cast<std::size_t>(tile)])
        out.push_back({box.x0 + tile * TiledPicture::kTileWidth, box.y0,
                       std::min(box.x0 + (tile + 1) * TiledPicture::kTileWidth, box.x1), box.y1});
  }

  void mark_drawn(bool shown, const Box& box, const TiledPicture& tiles) {
    drawn = shown;
    drawn_box = box;
    drawn_revision.assign(tiles.tile_revision.begin(), tiles.tile_revision.end());
  }

  // Copies the picture's pixels inside `boxes` into the bound draw framebuffer, the picture at `box`.
  void copy_into(const Box& box, const std::vector<Box>& boxes, int fb_height) const {
    if (width != box.x1 - box.x0 || height != box.y1 - box.y0) return;
    GLint previous = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    for (const Box& b : boxes) {
      const Box cut = b.intersect(box);
      if (cut.empty()) continue;
      // The texture's rows are the picture's top first; the framebuffer's from the bottom: flipped.
      glBlitFramebuffer(cut.x0 - box.x0, cut.y0 - box.y0, cut.x1 - box.x0, cut.y1 - box.y0, cut.x0, fb_height - cut.y0,
                        cut.x1, fb_height - cut.y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous));
  }
};

template <typename Picture>
PixelBox picture_box(const Picture& p) {
  return {p.left, p.top, p.left + p.tiles.picture.width, p.top + p.tiles.picture.height};
}

template <typename Picture>
bool picture_shown(const Picture& p) {
  return p.shown && !p.tiles.picture.rgba.empty();
}

namespace {
// The framebuffer pixels of the viewport rectangle (ImGui units), as draw_scene rounds them.
Box viewport_box(const PixelRect& rect, float scale) {
  const int x = static_cast<int>(std::lround(rect.x * scale)), y = static_cast<int>(std::lround(rect.y * scale));
  return {x, y, x + static_cast<int>(std::lround(rect.width * scale)), y + static_cast<int>(std::lround(rect.height * scale))};
}
}  // namespace

ViewerHost::ViewerHost(ViewerState& state, UiState& ui) : state_(state), ui_(ui) {
  IMGUI_CHECKVERSION();
  imgui_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  apply_theme();
  try {
    render::init_imgui_renderer();  // KeyScope's build of the backend, on the current GL table
    renderer_ = std::make_unique<render::SkeletonRenderer>();
  } catch (...) {
    ImGui::DestroyContext(imgui_);
    throw;
  }
}

ViewerHost::~ViewerHost() {
  layer_.reset();
  timeline_texture_.reset();
  threshold_texture_.reset();
  renderer_.reset();
  ImGui::SetCurrentContext(imgui_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(imgui_);
}

bool ViewerHost::draw_scene(const PixelRect& rect, int framebuffer_height, float pixel_scale) {
  const Scene scene = build_scene(state_, ui_.camera, ui_.scene);
  const float metres = state_.clip() ? static_cast<float>(state_.clip()->units_to_cm / 100.0) : 0.01f;
  // Spans into these vectors stay valid while render() runs.
  std::vector<std::vector<glm::vec3>> points(scene.skeletons.size());
  std::vector<std::vector<glm::vec3>> colours(scene.skeletons.size());
  std::vector<render::SkeletonDraw> draws;
  for (std::size_t s = 0; s < scene.skeletons.size(); ++s) {
    const SkeletonDraw& sk = scene.skeletons[s];
    for (const auto& p : sk.points) points[s].emplace_back(p.x(), p.y(), p.z());
    for (const auto& c : sk.point_colours) colours[s].emplace_back(c[0], c[1], c[2]);
    render::SkeletonDraw draw;
    draw.joints = points[s];
    draw.parents = sk.parents;
    draw.bone_colors = colours[s];
    const bool error_coloured = s == 1;
    draw.joints_follow_bone_colors = error_coloured;
    draw.opacity = sk.point_colours.empty() ? 1.0f : sk.point_colours.front()[3];
    draws.push_back(draw);
  }
  // The overlaid original is the ghost; draw opaque ones first as the renderer expects.
  render::SceneOptions options;
  options.metres_per_unit = metres;
  options.ground_height = scene.ground_height * metres;
  render::Viewport viewport;
  viewport.x = static_cast<int>(std::lround(rect.x * pixel_scale));
  viewport.width = static_cast<int>(std::lround(rect.width * pixel_scale));
  viewport.height = static_cast<int>(std::lround(rect.height * pixel_scale));
  viewport.y = framebuffer_height - static_cast<int>(std::lround(rect.y * pixel_scale)) - viewport.height;
  if (viewport.width <= 0 || viewport.height <= 0) return false;
  renderer_->render(viewport, scene.camera, options, draws);  // every pixel of it: sky, ground, skeletons
  return true;
}

void ViewerHost::frame(int width, int height, double dt_seconds) {
  ImGui::SetCurrentContext(imgui_);
  ImGui_ImplOpenGL3_NewFrame();
  ImGuiIO& io = ImGui::GetIO();
  if (!platform_) {
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    io.DeltaTime = dt_seconds > 0.0 ? static_cast<float>(dt_seconds) : 1.0f / 60.0f;
  }
  using Clock = std::chrono::steady_clock;
  const auto ms_since = [](Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
  };
  if (!timeline_texture_) timeline_texture_ = std::make_unique<PictureTexture>();
  if (!threshold_texture_) threshold_texture_ = std::make_unique<PictureTexture>();
  auto t = Clock::now();
  ImGui::NewFrame();
  state_.playback().advance(dt_seconds);
  const PixelRect viewport = draw_ui(state_, ui_);
  ImGui::Render();
  times_.panels_ms = ms_since(t);

  t = Clock::now();
  glViewport(0, 0, width, height);
  const float scale = io.DisplaySize.x > 0 ? static_cast<float>(width) / io.DisplaySize.x : 1.0f;
  // No clear of the whole window: draw_imgui copies the panel layer over everything outside the
  // viewport, and the renderer draws every pixel of the viewport (and clears its depth there).
  // Only a viewport the renderer did not draw is cleared here.
  if (!draw_scene(viewport, height, scale)) {
    const Box hole = viewport_box(viewport, scale).intersect(Box{0, 0, width, height});
    if (!hole.empty()) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(hole.x0, height - hole.y1, hole.x1 - hole.x0, hole.y1 - hole.y0);
      glClearColor(0.08f, 0.085f, 0.095f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      glDisable(GL_SCISSOR_TEST);
    }
  }
  if (profile_gl_) glFinish();
  times_.viewport_ms = ms_since(t);

  t = Clock::now();
  draw_imgui(width, height, viewport, scale);
  if (profile_gl_) glFinish();
  times_.imgui_draw_ms = ms_since(t);
}

long long ViewerHost::last_redrawn_pixels() const {
  if (persistent_) return persistent_redrawn_;
  return layer_ ? layer_->redrawn_pixels : 0;
}

void ViewerHost::set_persistent_framebuffer(bool persistent) {
  if (persistent == persistent_) return;
  persistent_ = persistent;
  layer_.reset();  // a layer is only kept without a persistent framebuffer
  invalidate_framebuffer();
}

void ViewerHost::invalidate_framebuffer() {
  panel_damage_.forget();
  if (layer_) layer_->damage.forget();  // the layer's own content is still right; cheap to redo
}

namespace {
// `box` without `hole`: at most four boxes (above, below, left, right of it), not overlapping.
void subtract(const PixelBox& box, const PixelBox& hole, std::vector<PixelBox>& out) {
  const PixelBox cut = box.intersect(hole);
  if (cut.empty()) {
    if (!box.empty()) out.push_back(box);
    return;
  }
  const PixelBox pieces[] = {{box.x0, box.y0, box.x1, cut.y0},
                             {box.x0, cut.y1, box.x1, box.y1},
                             {box.x0, cut.y0, cut.x0, cut.y1},
                             {cut.x1, cut.y0, box.x1, cut.y1}};
  for (const PixelBox& piece : pieces)
    if (!piece.empty()) out.push_back(piece);
}
}  // namespace

// With a persistent framebuffer the panels outside the viewport are the last frame's but for
// the damaged boxes: those are cleared and redrawn in place (cut around the viewport, which
// draw_scene has just drawn whole), then every list is drawn cut to the viewport over the scene,
// as the layer path does. No texture, no copy of the panels: the same pixels.
void ViewerHost::draw_imgui_in_place(ImDrawData& data, int width, int height, const PixelBox& hole, float scale) {
  // A viewport that moved leaves panels to draw where it was: the whole picture again (only a
  // new size or layout moves it).
  if (!(hole == last_hole_)) panel_damage_.forget();
  last_hole_ = hole;
  std::vector<PixelBox> pieces;
  for (const PixelBox& box : panel_damage_.damage_boxes(data, scale, width, height, picture_damage()))
    subtract(box, hole, pieces);
  persistent_redrawn_ = 0;
  if (!pieces.empty()) {
    glEnable(GL_SCISSOR_TEST);
    glClearColor(0.08f, 0.085f, 0.095f, 1.0f);
    for (const PixelBox& piece : pieces) {
      glScissor(piece.x0, height - piece.y1, piece.x1 - piece.x0, piece.y1 - piece.y0);
      glClear(GL_COLOR_BUFFER_BIT);
      persistent_redrawn_ += piece.area();
    }
    glDisable(GL_SCISSOR_TEST);
    copy_pictures(pieces, height);
    panel_damage_.draw_cut(data, pieces, scale, height);
    glDisable(GL_SCISSOR_TEST);
  }
  if (!hole.empty()) panel_damage_.draw_cut(data, {hole}, scale, height);
  changed_ = std::move(pieces);
  if (!hole.empty()) changed_.push_back(hole);
}

std::vector<PixelBox> ViewerHost::picture_damage() const {
  std::vector<PixelBox> out;
  timeline_texture_->damage(picture_shown(ui_.timeline_picture), picture_box(ui_.timeline_picture),
                            ui_.timeline_picture.tiles, out);
  threshold_texture_->damage(picture_shown(ui_.threshold_picture), picture_box(ui_.threshold_picture),
                             ui_.threshold_picture.tiles, out);
  return out;
}

// Copies the panels' pictures inside `boxes` into the bound framebuffer (every pixel of them
// that a box holds: the boxes include every change of the pictures), before ImGui's lists.
void ViewerHost::copy_pictures(const std::vector<PixelBox>& boxes, int height) {
  const auto copy = [&](PictureTexture& texture, const auto& picture) {
    const bool shown = picture_shown(picture);
    if (shown) texture.copy_into(picture_box(picture), boxes, height);
    texture.mark_drawn(shown, picture_box(picture), picture.tiles);
  };
  copy(*timeline_texture_, ui_.timeline_picture);
  copy(*threshold_texture_, ui_.threshold_picture);
}

void ViewerHost::draw_imgui(int width, int height, const PixelRect& viewport, float scale) {
  ImDrawData* data = ImGui::GetDrawData();
  if (data == nullptr || width <= 0 || height <= 0) return;
  timeline_texture_->upload(ui_.timeline_picture.tiles);
  threshold_texture_->upload(ui_.threshold_picture.tiles);
  const Box screen{0, 0, width, height};
  if (persistent_) {
    draw_imgui_in_place(*data, width, height, viewport_box(viewport, scale).intersect(screen), scale);
    return;
  }
  changed_.assign(1, screen);
  if (!layer_) layer_ = std::make_unique<UiLayer>();
  UiLayer& layer = *layer_;
  layer.ensure(width, height);
  const std::vector<Box> boxes = layer.damage.damage_boxes(*data, scale, width, height, picture_damage());

  // Redraw the changed boxes of the layer: cleared, then the lists cut to them in one draw.
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  layer.redrawn_pixels = 0;
  if (!boxes.empty()) {
    glBindFramebuffer(GL_FRAMEBUFFER, layer.framebuffer);
    glViewport(0, 0, width, height);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(0.08f, 0.085f, 0.095f, 1.0f);
    for (const Box& box : boxes) {
      glScissor(box.x0, height - box.y1, box.x1 - box.x0, box.y1 - box.y0);
      glClear(GL_COLOR_BUFFER_BIT);
      layer.redrawn_pixels += box.area();
    }
    glDisable(GL_SCISSOR_TEST);
    copy_pictures(boxes, height);
    layer.damage.draw_cut(*data, boxes, scale, height);
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  }

  // The layer around the viewport (a copy, no blending), then every list cut to the viewport
  // over the scene. The viewport's box is the one draw_scene uses.
  const Box hole = viewport_box(viewport, scale).intersect(screen);
  std::vector<Box> around;
  subtract(screen, hole, around);  // the whole screen when there is no viewport
  glDisable(GL_SCISSOR_TEST);  // the scissor would cut the copy too
  glBindFramebuffer(GL_READ_FRAMEBUFFER, layer.framebuffer);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previous));
  for (const Box& b : around) {
    if (b.empty()) continue;
    const int y0 = height - b.y1, y1 = height - b.y0;  // GL rows from the bottom
    glBlitFramebuffer(b.x0, y0, b.x1, y1, b.x0, y0, b.x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  if (!hole.empty()) layer.damage.draw_cut(*data, {hole}, scale, height);
}

void ViewerHost::viewport_only(int width, int height) {
  invalidate_framebuffer();  // the panels' pixels are gone from the framebuffer
  const PixelRect rect{0, 0, static_cast<float>(width), static_cast<float>(height)};
  update_camera(state_, ui_, rect);
  glViewport(0, 0, width, height);
  glClearColor(0.08f, 0.085f, 0.095f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_scene(rect, height, 1.0f);
}

void ViewerHost::handle_requests(int width, int height) {
  if (ui_.want_screenshot) {
    ui_.want_screenshot = false;
    try {
      render::write_png(ui_.screenshot_path, read_framebuffer(width, height));
      ui_.message = "screenshot saved to " + ui_.screenshot_path;
      ui_.message_is_error = false;
    } catch (const std::exception& e) {
      ui_.message = e.what();
      ui_.message_is_error = true;
    }
  }
  if (ui_.want_export) {
    ui_.want_export = false;
    try {
      const std::string json = state_.export_json();
      if (json.empty()) throw std::runtime_error("no key-frames to export");
      io::write_file_atomic(ui_.export_path, json);
      ui_.message = std::to_string(state_.extraction().keys.size()) + " key-frames saved to " + ui_.export_path;
      ui_.message_is_error = false;
    } catch (const std::exception& e) {
      ui_.message = e.what();
      ui_.message_is_error = true;
    }
  }
}

render::Image read_framebuffer(int width, int height) {
  render::Image image(width, height);
  std::vector<std::uint8_t> bottom_up(image.rgba.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::memcpy(image.rgba.data() + static_cast<std::size_t>(y) * row,
                bottom_up.data() + static_cast<std::size_t>(height - 1 - y) * row, row);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;  // opaque
  return image;
}

}  // namespace keyscope::viewer
