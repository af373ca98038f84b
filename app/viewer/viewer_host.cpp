#include "viewer_host.hpp"

#include <imgui.h>

#include <glm/glm.hpp>

#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <vector>

#include "keyscope/render/camera.hpp"
#include "keyscope/render/gl.hpp"
#include "keyscope/render/imgui_backend.hpp"
#include "keyscope/render/readback.hpp"
#include "keyscope/render/skeleton_renderer.hpp"
#include "key_export.hpp"
#include "panel_layer.hpp"
#include "picture_texture.hpp"
#include "scene.hpp"

namespace keyscope::viewer {

namespace {

using Box = PixelBox;

// What the host clears to where nothing else draws: the panels' boxes before their lists, a
// viewport the renderer did not draw.
constexpr float kClearColour[] = {0.08f, 0.085f, 0.095f, 1.0f};

void clear_colour() { glClearColor(kClearColour[0], kClearColour[1], kClearColour[2], kClearColour[3]); }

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
  const Scene scene = build_scene(state_, ui_.prefs.camera, ui_.prefs.scene);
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
  state_.poll_runs();  // a background run's result, whole, before anything is drawn
  times_.swap_ms = ms_since(t);
  t = Clock::now();
  lay_out_unseen_once();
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
      clear_colour();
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

// ImGui decides a panel's scroll bar (and so the width its rows reflow to) from the size of the
// panel's content in the frame before. The first frame of a clip has no frame before, so the
// second would redraw most of the panels at new widths: a slow frame (about 6-12 ms of ImGui's
// draw on llvmpipe at 1280x720) in the middle of playing. One pass unseen first (no draw, no
// playback step) gives the first frame drawn its settled layout.
void ViewerHost::lay_out_unseen_once() {
  if (laid_out_ && laid_out_clip_ == state_.clip()) return;
  laid_out_ = true;
  laid_out_clip_ = state_.clip();
  ImGui::NewFrame();
  draw_ui(state_, ui_);
  ImGui::EndFrame();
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
    subtract_box(box, hole, pieces);
  persistent_redrawn_ = pieces.empty() ? 0 : redraw_boxes(data, pieces, height, scale, panel_damage_, panel_cut_);
  if (!hole.empty()) panel_cut_.draw(data, {hole}, scale, height, panel_damage_);
  changed_ = std::move(pieces);
  if (!hole.empty()) changed_.push_back(hole);
}

std::vector<PixelBox> ViewerHost::picture_damage() const {
  std::vector<PixelBox> out;
  timeline_texture_->damage(picture_shown(ui_.caches.timeline_picture), picture_box(ui_.caches.timeline_picture),
                            ui_.caches.timeline_picture.tiles, out);
  threshold_texture_->damage(picture_shown(ui_.caches.threshold_picture), picture_box(ui_.caches.threshold_picture),
                             ui_.caches.threshold_picture.tiles, out);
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
  copy(*timeline_texture_, ui_.caches.timeline_picture);
  copy(*threshold_texture_, ui_.caches.threshold_picture);
}

void ViewerHost::draw_imgui(int width, int height, const PixelRect& viewport, float scale) {
  ImDrawData* data = ImGui::GetDrawData();
  if (data == nullptr || width <= 0 || height <= 0) return;
  timeline_texture_->upload(ui_.caches.timeline_picture.tiles);
  threshold_texture_->upload(ui_.caches.threshold_picture.tiles);
  const Box screen{0, 0, width, height};
  if (persistent_) {
    draw_imgui_in_place(*data, width, height, viewport_box(viewport, scale).intersect(screen), scale);
    return;
  }
  changed_.assign(1, screen);
  if (!layer_) layer_ = std::make_unique<PanelLayer>();
  PanelLayer& layer = *layer_;
  layer.ensure(width, height);
  const std::vector<Box> boxes = layer.damage.damage_boxes(*data, scale, width, height, picture_damage());

  // Redraw the changed boxes of the layer: cleared, then the lists cut to them in one draw.
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  layer.redrawn_pixels = 0;
  if (!boxes.empty()) {
    glBindFramebuffer(GL_FRAMEBUFFER, layer.framebuffer());
    glViewport(0, 0, width, height);
    layer.redrawn_pixels = redraw_boxes(*data, boxes, height, scale, layer.damage, layer.cut);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  }

  // The layer around the viewport (a copy, no blending), then every list cut to the viewport
  // over the scene. The viewport's box is the one draw_scene uses.
  const Box hole = viewport_box(viewport, scale).intersect(screen);
  std::vector<Box> around;
  subtract_box(screen, hole, around);  // the whole screen when there is no viewport
  layer.copy_into(static_cast<GLuint>(previous), around);
  if (!hole.empty()) layer.cut.draw(*data, {hole}, scale, height, layer.damage);
}

long long ViewerHost::redraw_boxes(ImDrawData& data, const std::vector<PixelBox>& boxes, int height, float scale,
                                   const DrawDamageTracker& known, CutDrawer& cut) {
  long long redrawn = 0;
  glEnable(GL_SCISSOR_TEST);
  clear_colour();
  for (const Box& box : boxes) {
    glScissor(box.x0, height - box.y1, box.x1 - box.x0, box.y1 - box.y0);
    glClear(GL_COLOR_BUFFER_BIT);
    redrawn += box.area();
  }
  glDisable(GL_SCISSOR_TEST);
  copy_pictures(boxes, height);
  cut.draw(data, boxes, scale, height, known);
  glDisable(GL_SCISSOR_TEST);
  return redrawn;
}

void ViewerHost::viewport_only(int width, int height) {
  invalidate_framebuffer();  // the panels' pixels are gone from the framebuffer
  const PixelRect rect{0, 0, static_cast<float>(width), static_cast<float>(height)};
  update_camera(state_, ui_, rect);
  glViewport(0, 0, width, height);
  clear_colour();
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_scene(rect, height, 1.0f);
}

void ViewerHost::handle_requests(int width, int height) {
  if (ui_.requests.want_screenshot) {
    ui_.requests.want_screenshot = false;
    try {
      render::write_png(ui_.prefs.screenshot_path, render::read_framebuffer(width, height, /*opaque=*/true));
      ui_.requests.message = "screenshot saved to " + ui_.prefs.screenshot_path;
      ui_.requests.message_is_error = false;
    } catch (const std::exception& e) {
      ui_.requests.message = e.what();
      ui_.requests.message_is_error = true;
    }
  }
  if (ui_.requests.want_export) {
    ui_.requests.want_export = false;
    try {
      ui_.requests.message = export_keys(state_, ui_.prefs.export_path, ui_.prefs.export_resample);
      ui_.requests.message_is_error = false;
    } catch (const std::exception& e) {
      ui_.requests.message = e.what();
      ui_.requests.message_is_error = true;
    }
  }
}

}  // namespace keyscope::viewer
