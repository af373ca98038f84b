// `keyscope view FILE.bvh` (and `keyscope FILE.bvh`): the viewer window.
// GL comes from keyscope::render's table only: GLFW must not pull in the system GL header.
#include "keyscope/render/gl.hpp"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <iostream>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <string>
#include <thread>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "keyscope/render/window_context.hpp"
#include "viewer/dropped_files.hpp"
#include "viewer/library_bridge.hpp"
#include "viewer/viewer_host.hpp"
#include "viewer/viewer_state.hpp"

namespace keyscope::cli {

namespace {

struct ViewOptions {
  std::string file;
  int bench_frames = 0;
  int bench_weight_changes = 1;
  int frames = 0;
  std::string then_open;
  std::string screenshot;
  int width = 1280;
  int height = 720;
  std::string present = "auto";
  MotionOptions motion;  // every clip the window opens (the first, --then, dropped, typed)
};

// Files dropped on the window, opened by the loop (GLFW calls back with C strings only).
viewer::DroppedFiles g_dropped;

void on_drop(GLFWwindow*, int count, const char** paths) { g_dropped.add(count, paths); }

// Set when the window system lost what the window showed (uncovered, resized): the next frame
// presents the whole back buffer, which still holds the last frame.
bool g_present_everything = false;

void on_refresh(GLFWwindow*) { g_present_everything = true; }

// --present: regions when asked, or by default where they pay (a software renderer, which pays
// for every pixel it copies) and GLX has them.
render::PresentMode choose_present_mode(const std::string& asked, const render::WindowContext& window) {
  if (asked == "swap") return render::PresentMode::Swap;
  if (asked == "regions") {
    if (!window.can_present_regions())
      std::cerr << "keyscope view: --present regions needs GLX_MESA_copy_sub_buffer, which this display lacks; "
                   "swapping instead\n";
    return window.can_present_regions() ? render::PresentMode::Regions : render::PresentMode::Swap;
  }
  return window.can_present_regions() && window.software_renderer() ? render::PresentMode::Regions
                                                                     : render::PresentMode::Swap;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Every extraction makes and drops matrices of a few MB (the reconstruction, its forward
// kinematics, the error curves). glibc hands blocks that big out as fresh mmaps and gives them
// back on free, so each weight change paid page faults on all of them again (measured on 01_03:
// reconstruction + FK 16-22 ms, 3.5-7 ms with the blocks kept). Keep them in the heap instead.
void keep_big_blocks_in_the_heap() {
#ifdef __GLIBC__
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);  // glibc's largest allowed threshold
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
#endif
}

int run_viewer(const ViewOptions& options) {
  keep_big_blocks_in_the_heap();
  const bool bench = options.bench_frames > 0;
  const int scripted_frames = bench ? options.bench_frames : options.frames;

  viewer::ViewerState state(viewer::clip_file_loader(reading_of(options.motion)), viewer::library_extractor());
  if (!options.file.empty() && !state.open(options.file)) {
    // Scripted runs (tests, benchmarks) must not show a window over a clip that is not there.
    if (scripted_frames > 0) {
      std::cerr << state.load_error() << "\n";
      return 2;
    }
    std::cerr << state.load_error() << "\n";  // the window shows it too, and stays open
  }
  viewer::UiState ui;
  ui.path_field = options.file;

  render::WindowOptions window_options;
  window_options.width = options.width;
  window_options.height = options.height;
  window_options.title = "KeyScope";
  window_options.vsync = !bench;
  std::unique_ptr<render::WindowContext> window;
  try {
    window = std::make_unique<render::WindowContext>(window_options);
  } catch (const std::exception& e) {
    std::cerr << "keyscope view: cannot open a window: " << e.what()
              << "\n(no display? `keyscope render` draws the same offscreen)\n";
    return 1;
  }
  GLFWwindow* handle = window->handle();
  viewer::ViewerHost host(state, ui);
  ImGui_ImplGlfw_InitForOpenGL(handle, true);
  host.set_platform_backend(true);
  glfwSetDropCallback(handle, on_drop);
  glfwSetWindowRefreshCallback(handle, on_refresh);
  const render::PresentMode present = choose_present_mode(options.present, *window);
  // Presenting regions never swaps, so the back buffer keeps the last frame and the host draws
  // only what changed into it (no panel layer to copy); a swap leaves it undefined.
  host.set_persistent_framebuffer(present == render::PresentMode::Regions);
  // Regions have no vsync: the loop keeps the display's pace itself (scripted runs go flat out).
  const GLFWvidmode* mode = glfwGetVideoMode(glfwGetPrimaryMonitor());
  const double frame_period_s = 1.0 / (mode != nullptr && mode->refreshRate > 0 ? mode->refreshRate : 60);
  const bool pace = present == render::PresentMode::Regions && !bench && options.frames == 0;

  if (bench) state.playback().set_playing(true);
  std::vector<double> frame_ms, panels_ms, viewport_ms, imgui_ms, redrawn;
  host.set_profile_gl(bench);
  // Weight-change frames, measured apart from the others: whole frame, the state's update
  // (settings, extraction, reconstruction, errors), and the extraction's own time.
  std::vector<double> weight_frame_ms, weight_update_ms, weight_extraction_ms, weight_follow_up_ms;
  std::vector<double> weight_viewport_ms, weight_imgui_ms, weight_redrawn, weight_panels_ms, weight_present_ms;
  std::vector<double> present_ms;
  const int weight_changes = bench ? std::max(options.bench_weight_changes, 0) : 0;
  const int weight_stride = weight_changes > 0 ? std::max(scripted_frames / (weight_changes + 1), 1) : 0;
  int weight_changes_done = 0;
  int frame_index = 0;
  auto last = std::chrono::steady_clock::now();
  while (!glfwWindowShouldClose(handle)) {
    const auto start = std::chrono::steady_clock::now();
    glfwPollEvents();
    g_dropped.open_pending(state, ui);
    if (scripted_frames > 0 && !options.then_open.empty() && frame_index == scripted_frames / 2) {
      if (state.open(options.then_open)) {
        ui.camera_framed = false;
        if (bench || options.frames > 0) state.playback().set_playing(true);
      } else {
        std::cerr << state.load_error() << "\n";
      }
      ui.path_field = options.then_open;
    }
    // The benchmark moves the slider of the first joint that turns every `weight_stride` frames (half-way when there is
    // one change): that frame re-runs the extraction, the reconstruction and the error curve, and
    // is reported on its own. The slider goes down and up again in turns, so every change moves
    // keys.
    const bool weight_due = weight_stride > 0 && frame_index > 0 && frame_index % weight_stride == 0 &&
                            weight_changes_done < weight_changes && state.has_clip();
    const int weight_joint = weight_due ? viewer::first_turning_joint(state.clip()->motion) : -1;
    const bool weight_frame = weight_joint >= 0;
    if (weight_frame) {
      const double weight = state.request().joint_weights[static_cast<std::size_t>(weight_joint)];
      const auto update_start = std::chrono::steady_clock::now();
      state.set_joint_weight(weight_joint, weight_changes_done % 2 == 0 ? weight * 0.5 : weight * 2.0);
      weight_update_ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - update_start).count());
      weight_extraction_ms.push_back(state.extraction().time_ms);
      weight_follow_up_ms.push_back(state.extraction().follow_up_ms);
      ++weight_changes_done;
    }
    if (options.frames > 0 && frame_index == 0) state.playback().set_playing(true);
    if (!options.screenshot.empty() && scripted_frames > 0 && frame_index == scripted_frames - 1) {
      ui.screenshot_path = options.screenshot;
      ui.want_screenshot = true;
    }

    ImGui_ImplGlfw_NewFrame();
    const double dt = std::chrono::duration<double>(start - last).count();
    last = start;
    const int fb_w = window->framebuffer_width(), fb_h = window->framebuffer_height();
    host.frame(fb_w, fb_h, frame_index == 0 ? 0.0 : dt);
    host.handle_requests(fb_w, fb_h);
    const auto present_start = std::chrono::steady_clock::now();
    if (present == render::PresentMode::Regions) {
      std::vector<render::FramebufferBox> changed;
      for (const viewer::PixelBox& box : host.changed_boxes()) changed.push_back({box.x0, box.y0, box.x1, box.y1});
      if (g_present_everything) changed.assign(1, render::FramebufferBox{0, 0, fb_w, fb_h});
      g_present_everything = false;
      window->present(present, changed);
    } else {
      window->present(present);
    }
    if (bench) glFinish();  // the present's copy is part of the frame; measured apart
    const double present_time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - present_start).count();
    if (pace) std::this_thread::sleep_until(start + std::chrono::duration<double>(frame_period_s));
    if (bench) {
      glFinish();
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      if (weight_frame) {
        weight_frame_ms.push_back(ms);
        weight_viewport_ms.push_back(host.last_frame_times().viewport_ms);
        weight_imgui_ms.push_back(host.last_frame_times().imgui_draw_ms);
        weight_redrawn.push_back(static_cast<double>(host.last_redrawn_pixels()));
        weight_panels_ms.push_back(host.last_frame_times().panels_ms);
        weight_present_ms.push_back(present_time_ms);
      } else if (frame_index > 0) {  // frame 0 builds fonts and caches
        frame_ms.push_back(ms);
        panels_ms.push_back(host.last_frame_times().panels_ms);
        viewport_ms.push_back(host.last_frame_times().viewport_ms);
        imgui_ms.push_back(host.last_frame_times().imgui_draw_ms);
        redrawn.push_back(static_cast<double>(host.last_redrawn_pixels()));
        present_ms.push_back(present_time_ms);
      }
    }
    ++frame_index;
    if (scripted_frames > 0 && frame_index >= scripted_frames) break;
  }
  if (!ui.message.empty() && scripted_frames > 0) std::cout << ui.message << "\n";
  if (bench) {
    const auto slowest = frame_ms.empty() ? 0.0 : *std::max_element(frame_ms.begin(), frame_ms.end());
    std::cout << "clip " << (state.clip() ? state.clip()->name : "-") << ", " << window->framebuffer_width() << "x" << window->framebuffer_height()
              << ", " << frame_ms.size() << " frames playing (renderer: " << render::gl_renderer_string()
              << "; present: " << (present == render::PresentMode::Regions ? "regions" : "swap") << ")\n";
    std::cout << "median frame " << median(frame_ms) << " ms, slowest " << slowest << " ms\n";
    if (!weight_frame_ms.empty())
      std::cout << "weight-change frames (" << weight_frame_ms.size() << "): median " << median(weight_frame_ms)
                << " ms, slowest " << *std::max_element(weight_frame_ms.begin(), weight_frame_ms.end())
                << " ms; medians: extraction " << median(weight_extraction_ms)
                << " ms, reconstruction + FK + errors " << median(weight_follow_up_ms)
                << " ms, whole state update " << median(weight_update_ms) << " ms, panels "
                << median(weight_panels_ms) << " ms, 3D viewport " << median(weight_viewport_ms)
                << " ms, ImGui draw " << median(weight_imgui_ms) << " ms, present " << median(weight_present_ms)
                << " ms (panel pixels redrawn " << median(weight_redrawn) << ")\n";
    std::cout << "  medians: panels and state " << median(panels_ms) << " ms, 3D viewport " << median(viewport_ms)
              << " ms, ImGui draw " << median(imgui_ms) << " ms, present " << median(present_ms)
              << " ms (panel pixels redrawn " << median(redrawn) << " of "
              << window->framebuffer_width() * window->framebuffer_height() << ")\n";
  } else if (scripted_frames > 0) {
    std::cout << "ran " << frame_index << " frames; clip " << (state.clip() ? state.clip()->path : "-") << "\n";
  }
  ImGui_ImplGlfw_Shutdown();
  return 0;
}

}  // namespace

void register_view(CLI::App& app) {
  auto options = std::make_shared<ViewOptions>();
  CLI::App* view = app.add_subcommand("view", "Open the viewer window on a BVH clip");
  view->add_option("file", options->file, "BVH file to open (later: drop one on the window or type its path in the field; of several dropped at once, the first that loads opens)");
  view->add_option("--bench-frames", options->bench_frames,
                   "Run N whole-UI frames while playing, print the median and slowest frame time in ms, exit")
      ->check(CLI::PositiveNumber);
  view->add_option("--bench-weight-changes", options->bench_weight_changes,
                   "With --bench-frames: move a joint-weight slider this many times, evenly spread (default 1); "
                   "those frames are reported apart")
      ->check(CLI::NonNegativeNumber);
  view->add_option("--frames", options->frames, "Play N frames of the UI, then exit (scripted runs, smoke test)")
      ->check(CLI::PositiveNumber);
  view->add_option("--then", options->then_open,
                   "With --frames/--bench-frames: open this second file half-way through");
  view->add_option("--screenshot", options->screenshot,
                   "With --frames/--bench-frames: save the last frame as this PNG");
  view->add_option("--width", options->width, "Window width in pixels (default 1280)")->check(CLI::Range(320, 8192));
  view->add_option("--height", options->height, "Window height in pixels (default 720)")->check(CLI::Range(240, 8192));
  view->add_option("--present", options->present,
                   "How frames reach the window: regions (copy only the changed boxes; the back buffer keeps the "
                   "last frame, GLX_MESA_copy_sub_buffer), swap (swap buffers, redraw from a cached panel layer), "
                   "auto (default: regions on a software renderer that has them, else swap)")
      ->check(CLI::IsMember({"auto", "swap", "regions"}));
  add_motion_options(*view, options->motion);
  view->callback([options] { throw Exit{run_viewer(*options)}; });

  // `keyscope FILE.bvh` is `keyscope view FILE.bvh`; `keyscope --position-channels add FILE.bvh`
  // too (the root's own motion options, for this form only: a command has its own).
  auto root_file = std::make_shared<std::string>();
  auto root_motion = std::make_shared<MotionOptions>();
  app.add_option("file", *root_file, "A BVH file: opens the viewer on it (same as `keyscope view FILE`)");
  add_motion_options(app, *root_motion);
  app.callback([root_file, root_motion, &app] {
    if (root_file->empty() || !app.get_subcommands().empty()) return;
    if (!std::filesystem::exists(*root_file)) {
      std::cerr << "keyscope: \"" << *root_file << "\" is neither a command nor a file\n" << app.help();
      throw Exit{2};
    }
    ViewOptions direct;
    direct.file = *root_file;
    direct.motion = *root_motion;
    throw Exit{run_viewer(direct)};
  });
}

}  // namespace keyscope::cli
