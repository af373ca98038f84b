#include "viewer_host.hpp"

#include <imgui.h>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <vector>

#include "keyscope/io/atomic_file.hpp"
#include "keyscope/render/camera.hpp"
#include "keyscope/render/gl.hpp"
#include "keyscope/render/imgui_backend.hpp"
#include "keyscope/render/skeleton_renderer.hpp"
#include "scene.hpp"

namespace keyscope::viewer {

namespace {

// The viewer's camera works in the clip's units; the renderer's in metres.
render::OrbitCamera to_render_camera(const OrbitCamera& camera, float metres_per_unit) {
  render::OrbitCamera out;
  out.target = glm::vec3(camera.target.x(), camera.target.y(), camera.target.z()) * metres_per_unit;
  out.distance = camera.distance * metres_per_unit;
  constexpr float kRadians = 3.14159265358979f / 180.0f;
  out.yaw = camera.yaw_degrees * kRadians;
  out.pitch = camera.pitch_degrees * kRadians;
  out.fov_y = camera.fov_y_degrees * kRadians;
  return out;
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
  renderer_->render(viewport, to_render_camera(scene.camera, metres), options, draws);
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
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (profile_gl_) glFinish();
  times_.imgui_draw_ms = ms_since(t);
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
      io::write_file_atomic(ui_.export_path, key_frames_json(state_));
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

std::string key_frames_json(const ViewerState& state) {
  const ExtractionView& x = state.extraction();
  const ViewerClip* clip = state.clip();
  nlohmann::json j;
  j["file"] = clip ? clip->path : "";
  j["frames"] = clip ? clip->frame_count() : 0;
  j["frame_time"] = clip ? clip->motion.frame_time : 0.0;
  j["method"] = x.method;
  j["keys"] = x.keys;
  j["clusters"] = x.cluster_of_frame;
  j["threshold"] = {{"T", x.threshold_T}, {"D_T", x.threshold_D_T}, {"curve", x.dispersion_curve}};
  j["error"] = {{"eq7", x.eq7}, {"position_mean", x.position_mean_cm}, {"position_max", x.position_max_cm}};
  j["time_ms"] = x.time_ms;
  return j.dump(2) + "\n";
}

}  // namespace keyscope::viewer
