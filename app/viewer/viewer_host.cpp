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

namespace {

// An integer pixel box of the framebuffer, top-left origin, [x0, x1) x [y0, y1).
struct Box {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  long long area() const { return empty() ? 0 : static_cast<long long>(x1 - x0) * (y1 - y0); }
  Box intersect(const Box& o) const {
    return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
  }
  Box unite(const Box& o) const {
    if (empty()) return o;
    if (o.empty()) return *this;
    return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
  }
  bool operator==(const Box&) const = default;
};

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

}  // namespace

// The panels change little from one frame to the next (while playing: the frame number, the
// timeline's cursor, one line of the reconstruction panel), but under Mesa's software renderer
// drawing all of them, blended and textured over 1280x720, is the most expensive part of a frame.
// So ImGui draws into a texture of the host's own, and each frame redraws there only the boxes
// whose draw lists changed (a list's old and new extent when its vertices, indices or commands
// differ, appeared or went), cut to those boxes. The framebuffer then gets that layer copied
// around the 3D viewport, and inside the viewport the lists drawn directly over the scene (the
// viewport's own controls, tooltips, the timeline cursor's part there). The result is the
// pixels a full redraw gives: each command touches exactly the pixels it did, in the same order.
struct ViewerHost::UiLayer {
  GLuint framebuffer = 0;
  GLuint colour = 0;
  int width = 0;
  int height = 0;
  struct ListState {
    std::size_t hash = 0;
    Box extent;
  };
  std::unordered_map<const ImDrawList*, ListState> lists;  // lookups only: order never matters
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
    lists.clear();
    return true;
  }

  // The pixels a command can touch: its scissor box cut to the box of the vertices it draws
  // (a window's background is drawn under a clip rectangle of the whole screen).
  static Box command_extent(const ImDrawList& list, const ImDrawCmd& cmd, float scale, int fb_height) {
    if (cmd.UserCallback != nullptr) return {0, 0, 1 << 20, 1 << 20};
    if (cmd.ElemCount == 0) return {};
    float min_x = 1e30f, min_y = 1e30f, max_x = -1e30f, max_y = -1e30f;
    for (unsigned i = cmd.IdxOffset; i < cmd.IdxOffset + cmd.ElemCount && i < static_cast<unsigned>(list.IdxBuffer.Size); ++i) {
      const unsigned v = cmd.VtxOffset + list.IdxBuffer[static_cast<int>(i)];
      if (v >= static_cast<unsigned>(list.VtxBuffer.Size)) continue;
      const ImVec2 p = list.VtxBuffer[static_cast<int>(v)].pos;
      min_x = std::min(min_x, p.x);
      min_y = std::min(min_y, p.y);
      max_x = std::max(max_x, p.x);
      max_y = std::max(max_y, p.y);
    }
    if (max_x < min_x) return {};
    const Box vertices{static_cast<int>(std::floor(min_x * scale)) - 1, static_cast<int>(std::floor(min_y * scale)) - 1,
                       static_cast<int>(std::ceil(max_x * scale)) + 1, static_cast<int>(std::ceil(max_y * scale)) + 1};
    return backend_scissor(cmd.ClipRect, scale, fb_height).intersect(vertices);
  }

  static std::size_t hash_list(const ImDrawList& list) {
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

  // Draws the lists of `data` into the bound framebuffer, every command cut to `box`.
  static void draw_cut(ImDrawData* data, const Box& box, float scale, int fb_height) {
    std::vector<ImDrawList*> touched;
    std::vector<ImVec4> saved;  // every list's clip rectangles, in order, put back below
    for (int n = 0; n < data->CmdListsCount; ++n) {
      ImDrawList* list = data->CmdLists[n];
      bool any = false;
      for (ImDrawCmd& cmd : list->CmdBuffer) {
        saved.push_back(cmd.ClipRect);
        // A command none of whose pixels is in the box is left out (the backend skips an empty
        // clip rectangle), so the software renderer does not even transform its vertices.
        const bool reaches = !command_extent(*list, cmd, scale, fb_height).intersect(box).empty();
        const Box cut = backend_scissor(cmd.ClipRect, scale, fb_height).intersect(box);
        cmd.ClipRect = reaches && !cut.empty() ? clip_of_box(cut, scale) : ImVec4(0, 0, 0, 0);
        any = any || (reaches && !cut.empty());
      }
      if (any) touched.push_back(list);
    }
    if (!touched.empty()) {
      ImDrawData cut = *data;
      cut.CmdLists = touched.data();
      cut.CmdListsCount = static_cast<int>(touched.size());
      ImGui_ImplOpenGL3_RenderDrawData(&cut);
    }
    std::size_t at = 0;
    for (int n = 0; n < data->CmdListsCount; ++n)
      for (ImDrawCmd& cmd : data->CmdLists[n]->CmdBuffer) cmd.ClipRect = saved[at++];
  }
};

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
  renderer_.reset();
  ImGui::SetCurrentContext(imgui_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(imgui_);
}

void ViewerHost::draw_scene(const PixelRect& rect, int framebuffer_height, float pixel_scale) {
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
  if (viewport.width <= 0 || viewport.height <= 0) return;
  renderer_->render(viewport, scene.camera, options, draws);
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
  auto t = Clock::now();
  ImGui::NewFrame();
  state_.playback().advance(dt_seconds);
  const PixelRect viewport = draw_ui(state_, ui_);
  ImGui::Render();
  times_.panels_ms = ms_since(t);

  t = Clock::now();
  glViewport(0, 0, width, height);
  glClearColor(0.08f, 0.085f, 0.095f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const float scale = io.DisplaySize.x > 0 ? static_cast<float>(width) / io.DisplaySize.x : 1.0f;
  draw_scene(viewport, height, scale);
  if (profile_gl_) glFinish();
  times_.viewport_ms = ms_since(t);

  t = Clock::now();
  draw_imgui(width, height, viewport, scale);
  if (profile_gl_) glFinish();
  times_.imgui_draw_ms = ms_since(t);
}

long long ViewerHost::last_redrawn_pixels() const { return layer_ ? layer_->redrawn_pixels : 0; }

void ViewerHost::draw_imgui(int width, int height, const PixelRect& viewport, float scale) {
  ImDrawData* data = ImGui::GetDrawData();
  if (data == nullptr || width <= 0 || height <= 0) return;
  if (!layer_) layer_ = std::make_unique<UiLayer>();
  UiLayer& layer = *layer_;
  const Box screen{0, 0, width, height};
  std::vector<Box> dirty;
  if (layer.ensure(width, height)) dirty.push_back(screen);

  // Which boxes changed since the last frame.
  std::unordered_map<const ImDrawList*, UiLayer::ListState> now;
  now.reserve(static_cast<std::size_t>(data->CmdListsCount));
  for (int n = 0; n < data->CmdListsCount; ++n) {
    const ImDrawList* list = data->CmdLists[n];
    UiLayer::ListState state;
    state.hash = UiLayer::hash_list(*list);
    for (const ImDrawCmd& cmd : list->CmdBuffer) state.extent = state.extent.unite(UiLayer::command_extent(*list, cmd, scale, height));
    state.extent = state.extent.intersect(screen);
    const auto before = layer.lists.find(list);
    if (before == layer.lists.end()) {
      dirty.push_back(state.extent);
    } else if (before->second.hash != state.hash || !(before->second.extent == state.extent)) {
      dirty.push_back(before->second.extent);
      dirty.push_back(state.extent);
    }
    now.emplace(list, state);
  }
  for (const auto& [list, state] : layer.lists)
    if (now.find(list) == now.end()) dirty.push_back(state.extent);
  layer.lists = std::move(now);
  // Boxes that overlap are redrawn as one; a handful stay separate (the toolbar's frame number
  // and the timeline's cursor are far apart, and their union would be the whole window).
  std::vector<Box> boxes;
  for (Box box : dirty) {
    if (box.empty()) continue;
    for (bool merged = true; merged;) {
      merged = false;
      for (std::size_t i = 0; i < boxes.size(); ++i)
        if (!boxes[i].intersect(box).empty()) {
          box = box.unite(boxes[i]);
          boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(i));
          merged = true;
          break;
        }
    }
    boxes.push_back(box);
  }

  // Redraw the changed boxes of the layer.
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
      UiLayer::draw_cut(data, box, scale, height);
      glEnable(GL_SCISSOR_TEST);
      layer.redrawn_pixels += box.area();
    }
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  }

  // The layer around the viewport (a copy, no blending), then every list cut to the viewport
  // over the scene. The viewport's box is the one draw_scene uses.
  const int vx = static_cast<int>(std::lround(viewport.x * scale));
  const int vw = static_cast<int>(std::lround(viewport.width * scale));
  const int vh = static_cast<int>(std::lround(viewport.height * scale));
  const int vy = static_cast<int>(std::lround(viewport.y * scale));
  const Box hole = Box{vx, vy, vx + vw, vy + vh}.intersect(screen);
  const Box around[] = {{0, 0, width, hole.y0},
                        {0, hole.y1, width, height},
                        {0, hole.y0, hole.x0, hole.y1},
                        {hole.x1, hole.y0, width, hole.y1}};
  glDisable(GL_SCISSOR_TEST);  // the scissor would cut the copy too
  glBindFramebuffer(GL_READ_FRAMEBUFFER, layer.framebuffer);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previous));
  for (const Box& b : hole.empty() ? std::vector<Box>{screen} : std::vector<Box>(std::begin(around), std::end(around))) {
    if (b.empty()) continue;
    const int y0 = height - b.y1, y1 = height - b.y0;  // GL rows from the bottom
    glBlitFramebuffer(b.x0, y0, b.x1, y1, b.x0, y0, b.x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  if (!hole.empty()) UiLayer::draw_cut(data, hole, scale, height);
}

void ViewerHost::viewport_only(int width, int height) {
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
