#include "draw_damage.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "draw_triangles.hpp"

namespace keyscope::viewer {

namespace {

using Box = PixelBox;

// Neighbouring triangles (in draw order) that appeared or went are first taken as one box while
// that wastes at most this many pixels: a glyph's two triangles, a line of text, a curve's steps.
constexpr long long kRunSlack = 64;
// At most this many damage boxes are drawn (more are joined, cheapest first).
constexpr std::size_t kMaxDamageBoxes = 32;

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

}  // namespace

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

const ListTriangles* DrawDamageTracker::known_triangles(const ImDrawList* list, float scale, int fb_height) const {
  const State& st = *state_;
  if (!st.valid || st.scale != scale || st.height != fb_height) return nullptr;
  const auto found = st.lists.find(list);
  return found == st.lists.end() ? nullptr : &found->second.triangles;
}

}  // namespace keyscope::viewer
