#include "draw_cut.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "draw_damage.hpp"
#include "draw_triangles.hpp"
#include "keyscope/render/imgui_backend.hpp"

namespace keyscope::viewer {

// The vectors cut_draw works in, kept from one frame to the next so that it allocates nothing
// once they have grown (ImVector's resize(0) keeps its memory, clear() would not).
struct CutScratch {
  struct Run {
    unsigned first = 0, end = 0;  // the command's indices [first, end), whole triangles
  };
  std::vector<std::vector<Run>> runs;  // per box
  std::vector<std::size_t> reached;
  std::vector<PixelBox> cuts;
  std::vector<ImDrawList*> touched;
  std::vector<ImVector<ImDrawCmd>> cut_commands;  // per list
  std::vector<std::size_t> swapped;
};

namespace {

using Box = PixelBox;

// A command's copy for a box draws the runs of its triangles that reach the box; runs closer
// than this many triangles are drawn as one (a draw call costs more than a few clipped triangles).
constexpr unsigned kRunGap = 128;

ImVec4 clip_of_box(const Box& box, float scale) {
  return ImVec4(static_cast<float>(box.x0) / scale, static_cast<float>(box.y0) / scale,
                static_cast<float>(box.x1) / scale, static_cast<float>(box.y1) / scale);
}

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

CutDrawer::CutDrawer() : scratch_(std::make_unique<CutScratch>()) {}
CutDrawer::~CutDrawer() = default;

void CutDrawer::draw(ImDrawData& data, const std::vector<PixelBox>& boxes, float scale, int fb_height,
                     const DrawDamageTracker& known) {
  const auto kept = [&](int n) { return known.known_triangles(data.CmdLists[n], scale, fb_height); };
  cut_draw(data, boxes, scale, fb_height, kept, *scratch_);
}

}  // namespace keyscope::viewer
