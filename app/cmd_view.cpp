// `keyscope view FILE.bvh` (and `keyscope FILE.bvh`): the viewer window.
// GL comes from keyscope::render's table only: GLFW must not pull in the system GL header.
#include "keyscope/render/gl.hpp"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <iostream>
#include <ostream>
#include <sstream>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <string>
#include <thread>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "keyscope/io/atomic_file.hpp"
#include "keyscope/render/window_context.hpp"
#include "viewer/core_sharing.hpp"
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
  std::string bench_frame_log;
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

// How long the frame of a change waits for its run on a clip under RunScheduling's
// long_clip_frames: room for 01_03's weight-change run (a 4-6 ms state update on the quiet
// machine, performance.md) while the whole frame stays within 16 ms.
constexpr double kSameFrameWaitMs = 9.0;

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// One measured frame of --bench-frames: the whole frame (to the end of its GL work and present)
// and its parts as the host times them, in ms, and the panel pixels it redrew.
struct FrameFigures {
  double frame_ms = 0.0;
  double swap_ms = 0.0;  // a background run's result put in place
  double panels_ms = 0.0;
  double viewport_ms = 0.0;
  double imgui_ms = 0.0;
  double present_ms = 0.0;
  double redrawn_pixels = 0.0;
};

// A frame that moved a weight slider: the frame's figures and its state update's (the settings,
// the run's start, and the run itself where it lands in this frame).
struct WeightChangeFigures {
  FrameFigures frame;
  double update_ms = 0.0;
};

// A weight change's run, once its result is shown: the extraction's and the follow-up's time
// as the run times them, and the wall time from the change to the result in place.
struct RunFigures {
  double extraction_ms = 0.0;
  double follow_up_ms = 0.0;
  double wall_ms = 0.0;
  bool same_frame = false;  // landed in the frame of the change
  FrameFigures landing;     // the frame that swapped the result in
};

// The --bench-frames report: playing frames and weight-change frames apart (frame 0, which
// builds fonts and caches, is in neither).
class BenchReport {
 public:
  void add_playing(const FrameFigures& figures) { playing_.push_back(figures); }
  void add_weight_change(const WeightChangeFigures& figures) { weight_changes_.push_back(figures); }
  void add_run(const RunFigures& figures) { runs_.push_back(figures); }

  // `setting`: what the first line names after the frame count (renderer, present mode).
  void print(std::ostream& out, const std::string& clip, int width, int height, const std::string& setting) const {
    const auto frame = [](const FrameFigures& f) { return f.frame_ms; };
    out << "clip " << clip << ", " << width << "x" << height << ", " << playing_.size() << " frames playing ("
        << setting << ")\n";
    out << "median frame " << median_of(playing_, frame) << " ms, slowest " << slowest_of(playing_, frame) << " ms\n";
    if (!weight_changes_.empty()) {
      const auto part = [](double FrameFigures::*field) {
        return [field](const WeightChangeFigures& w) { return w.frame.*field; };
      };
      const auto& w = weight_changes_;
      out << "weight-change frames (" << w.size() << "): median " << median_of(w, part(&FrameFigures::frame_ms))
          << " ms, slowest " << slowest_of(w, part(&FrameFigures::frame_ms)) << " ms; medians: state update "
          << median_of(w, &WeightChangeFigures::update_ms) << " ms, panels "
          << median_of(w, part(&FrameFigures::panels_ms)) << " ms, 3D viewport "
          << median_of(w, part(&FrameFigures::viewport_ms)) << " ms, ImGui draw "
          << median_of(w, part(&FrameFigures::imgui_ms)) << " ms, present "
          << median_of(w, part(&FrameFigures::present_ms)) << " ms (panel pixels redrawn "
          << median_of(w, part(&FrameFigures::redrawn_pixels)) << ")\n";
      const auto& r = runs_;
      const auto same_frame = std::count_if(r.begin(), r.end(), [](const RunFigures& f) { return f.same_frame; });
      out << "weight-change runs (" << r.size() << " shown, " << same_frame << " in the frame of the change): "
          << "median " << median_of(r, &RunFigures::wall_ms) << " ms, slowest " << slowest_of(r, &RunFigures::wall_ms)
          << " ms from the change to the new keys; medians: extraction " << median_of(r, &RunFigures::extraction_ms)
          << " ms, reconstruction + FK + errors " << median_of(r, &RunFigures::follow_up_ms)
          << " ms\n";
      const auto landing = [](double FrameFigures::*field) {
        return [field](const RunFigures& f) { return f.landing.*field; };
      };
      out << "frames that swapped the results in (" << r.size() << "): median "
          << median_of(r, landing(&FrameFigures::frame_ms)) << " ms, slowest "
          << slowest_of(r, landing(&FrameFigures::frame_ms)) << " ms; medians: swap "
          << median_of(r, landing(&FrameFigures::swap_ms)) << " ms, panels "
          << median_of(r, landing(&FrameFigures::panels_ms)) << " ms, 3D viewport "
          << median_of(r, landing(&FrameFigures::viewport_ms)) << " ms, ImGui draw "
          << median_of(r, landing(&FrameFigures::imgui_ms)) << " ms, present "
          << median_of(r, landing(&FrameFigures::present_ms)) << " ms (panel pixels redrawn "
          << median_of(r, landing(&FrameFigures::redrawn_pixels)) << ")\n";
    }
    {
      std::vector<double> every = column(playing_, &FrameFigures::frame_ms);
      for (const WeightChangeFigures& f : weight_changes_) every.push_back(f.frame.frame_ms);
      out << "slowest frame, weight changes included: "
          << (every.empty() ? 0.0 : *std::max_element(every.begin(), every.end())) << " ms\n";
    }
    const auto& p = playing_;
    out << "  medians: panels and state " << median_of(p, &FrameFigures::panels_ms) << " ms, 3D viewport "
        << median_of(p, &FrameFigures::viewport_ms) << " ms, ImGui draw " << median_of(p, &FrameFigures::imgui_ms)
        << " ms, present " << median_of(p, &FrameFigures::present_ms) << " ms (panel pixels redrawn "
        << median_of(p, &FrameFigures::redrawn_pixels) << " of " << width * height << ")\n";
  }

 private:
  template <typename Row, typename Field>
  static std::vector<double> column(const std::vector<Row>& rows, Field field) {
    std::vector<double> values;
    values.reserve(rows.size());
    for (const Row& row : rows) values.push_back(std::invoke(field, row));
    return values;
  }
  template <typename Row, typename Field>
  static double median_of(const std::vector<Row>& rows, Field field) {
    return median(column(rows, field));
  }
  template <typename Row, typename Field>
  static double slowest_of(const std::vector<Row>& rows, Field field) {
    const std::vector<double> values = column(rows, field);
    return values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
  }

  std::vector<FrameFigures> playing_;
  std::vector<WeightChangeFigures> weight_changes_;
  std::vector<RunFigures> runs_;
};

// --bench-frame-log: every frame of the benchmark on a line of its own, frame 0 included, to
// find where the slowest ones go (the report gives medians and the slowest only).
class FrameLog {
 public:
  // `start`: when the frame began. It is logged in seconds on the system's monotonic clock
  // (steady_clock is CLOCK_MONOTONIC on Linux), the clock `perf record -k CLOCK_MONOTONIC` stamps
  // its samples with, so a slow frame can be lined up with a system-wide trace
  // (scripts/attribute-frame-spikes.sh).
  void add(int index, const char* kind, const FrameFigures& f, bool run_pending,
           std::chrono::steady_clock::time_point start) {
    char start_s[32];  // to the microsecond: the default 6 significant digits would round to 0.1 s
    std::snprintf(start_s, sizeof start_s, "%.6f", std::chrono::duration<double>(start.time_since_epoch()).count());
    text_ << index << ',' << kind << ',' << f.frame_ms << ',' << f.swap_ms << ',' << f.panels_ms << ','
          << f.viewport_ms << ',' << f.imgui_ms << ',' << f.present_ms << ',' << f.redrawn_pixels << ','
          << (run_pending ? 1 : 0) << ',' << start_s << '\n';
  }
  // Written whole, atomically (io::write_file_atomic); false (and why on stderr) when it cannot be.
  bool write(const std::string& path) const {
    try {
      io::write_file_atomic(path, std::string(kHeader) + text_.str());
      return true;
    } catch (const io::FileWriteError& e) {
      std::cerr << "error: " << e.what() << "\n";  // it names the file, as every other write's error
      return false;
    }
  }

 private:
  static constexpr const char* kHeader =
      "frame,kind,frame_ms,swap_ms,panels_ms,viewport_ms,imgui_draw_ms,present_ms,panel_pixels_redrawn,run_pending,"
      "start_s\n";
  std::ostringstream text_;
};

// What a scripted run (--frames, --bench-frames) does to the state before its frames: the
// second file half-way (--then), the benchmark's weight changes, playing from the start, the
// screenshot of the last frame.
class Script {
 public:
  explicit Script(const ViewOptions& options)
      : options_(options),
        bench_(options.bench_frames > 0),
        frames_(bench_ ? options.bench_frames : options.frames),
        weight_changes_(bench_ ? std::max(options.bench_weight_changes, 0) : 0),
        weight_stride_(weight_changes_ > 0 ? std::max(frames_ / (weight_changes_ + 1), 1) : 0) {}

  bool bench() const { return bench_; }
  int frames() const { return frames_; }  // 0: the user's window, not a scripted run
  bool done(int frames_run) const { return frames_ > 0 && frames_run >= frames_; }

  // Before frame `index`: true when this frame moved a weight slider, its update's figures in `figures`.
  bool before_frame(int index, viewer::ViewerState& state, viewer::UiState& ui, WeightChangeFigures& figures) {
    if (frames_ > 0 && !options_.then_open.empty() && index == frames_ / 2) open_second_file(state, ui);
    const bool weight_frame = change_weight(index, state, figures);
    if (options_.frames > 0 && index == 0) state.playback().set_playing(true);
    if (!options_.screenshot.empty() && frames_ > 0 && index == frames_ - 1) {
      state.finish_runs();  // the picture of every change made, however long its run took
      ui.prefs.screenshot_path = options_.screenshot;
      ui.requests.want_screenshot = true;
    }
    return weight_frame;
  }

  // After a frame: the figures of the benchmark's run once its result is shown.
  void after_frame(const viewer::ViewerState& state, BenchReport& report, const FrameFigures& frame) {
    if (!awaiting_run_ || state.run_pending()) return;
    awaiting_run_ = false;
    report.add_run({state.extraction().time_ms, state.extraction().follow_up_ms, state.last_run_wall_ms(),
                    landed_in_change_frame_, frame});
  }

 private:
  void open_second_file(viewer::ViewerState& state, viewer::UiState& ui) const {
    if (state.open(options_.then_open)) {
      ui.requests.frame_camera = true;
      state.playback().set_playing(true);  // a scripted run plays the second clip too
    } else {
      std::cerr << state.load_error() << "\n";
    }
    ui.prefs.path_field = options_.then_open;
  }

  // The benchmark moves the slider of the first joint that turns every `weight_stride_` frames
  // (half-way when there is one change), each change once the previous one's keys are shown
  // (a long clip's run takes longer than the stride): that frame starts the run, and is reported
  // on its own; so is the run. The slider goes down and up again in turns, so every change
  // moves keys.
  bool change_weight(int index, viewer::ViewerState& state, WeightChangeFigures& figures) {
    const bool due = weight_stride_ > 0 && index > 0 && index >= next_change_ &&
                     weight_changes_done_ < weight_changes_ && state.has_clip() && !state.run_pending();
    if (!due) return false;
    if (turning_clip_ != state.clip()) {  // a scan of every channel: once per clip, not per change
      turning_clip_ = state.clip();
      turning_joint_ = viewer::first_turning_joint(state.clip()->motion);
    }
    if (turning_joint_ < 0) return false;
    const double weight = state.request().joint_weights[static_cast<std::size_t>(turning_joint_)];
    const auto start = std::chrono::steady_clock::now();
    state.set_joint_weight(turning_joint_, weight_changes_done_ % 2 == 0 ? weight * 0.5 : weight * 2.0);
    figures.update_ms = ms_since(start);
    ++weight_changes_done_;
    next_change_ = index + weight_stride_;
    awaiting_run_ = true;
    landed_in_change_frame_ = !state.run_pending();
    return true;
  }

  const ViewOptions& options_;
  const bool bench_;
  const int frames_;
  const int weight_changes_;
  const int weight_stride_;
  int weight_changes_done_ = 0;
  int next_change_ = weight_stride_;
  const viewer::LoadedClip* turning_clip_ = nullptr;
  int turning_joint_ = -1;
  bool awaiting_run_ = false;
  bool landed_in_change_frame_ = false;
};

// Hands the frame (fb_width x fb_height) to the window: with regions, the boxes the host changed
// (all of it after an expose). Returns the present's time in ms (to the end of its GL work when
// `finish`).
double present_frame(render::WindowContext& window, const viewer::ViewerHost& host, render::PresentMode present,
                     int fb_width, int fb_height, bool finish) {
  const auto start = std::chrono::steady_clock::now();
  if (present == render::PresentMode::Regions) {
    std::vector<render::FramebufferBox> changed;
    for (const viewer::PixelBox& box : host.changed_boxes()) changed.push_back({box.x0, box.y0, box.x1, box.y1});
    if (g_present_everything) changed.assign(1, render::FramebufferBox{0, 0, fb_width, fb_height});
    g_present_everything = false;
    window.present(present, changed);
  } else {
    window.present(present);
  }
  if (finish) glFinish();  // the present's copy is part of the frame; measured apart
  return ms_since(start);
}

FrameFigures host_figures(const viewer::ViewerHost& host, double frame_ms, double present_ms) {
  const viewer::ViewerHost::FrameTimes& times = host.last_frame_times();
  return {frame_ms, times.swap_ms, times.panels_ms, times.viewport_ms, times.imgui_draw_ms, present_ms,
          static_cast<double>(host.last_redrawn_pixels())};
}

// The window at --width x --height; null (and why on stderr) when there is no display.
std::unique_ptr<render::WindowContext> open_window(const ViewOptions& options, bool vsync) {
  render::WindowOptions window_options;
  window_options.width = options.width;
  window_options.height = options.height;
  window_options.title = "KeyScope";
  window_options.vsync = vsync;
  try {
    return std::make_unique<render::WindowContext>(window_options);
  } catch (const std::exception& e) {
    std::cerr << "keyscope view: cannot open a window: " << e.what()
              << "\n(no display? `keyscope render` draws the same offscreen)\n";
    return nullptr;
  }
}

int run_viewer(const ViewOptions& options) {
  keep_big_blocks_in_the_heap();
  Script script(options);

  // A change's result lands in its own frame on a short clip (or a run in the background
  // still landing in the next frame or so when it takes longer); a long clip's never holds a
  // frame up: its keys appear when the run ends.
  viewer::RunScheduling scheduling;
  scheduling.wait_ms = kSameFrameWaitMs;
  scheduling.long_wait_ms = 0.0;
  scheduling.warm_up = true;
  scheduling.background_priority = true;
  viewer::ViewerState state(viewer::clip_file_loader(reading_of(options.motion), scheduling.long_clip_frames),
                            viewer::library_extractor(),
                            scheduling);
  if (!options.file.empty() && !state.open(options.file)) {
    std::cerr << state.load_error() << "\n";  // the window shows it too, and stays open
    // Scripted runs (tests, benchmarks) must not show a window over a clip that is not there.
    if (script.frames() > 0) return 2;
  }
  viewer::UiState ui;
  ui.prefs.path_field = options.file;

  // Starting on a long clip: llvmpipe (if that is the driver) rasterizes on this thread, the
  // runs have the other cores (core_sharing.hpp). Before the window: llvmpipe reads it once.
  const bool drawing_thread_rasterizes =
      state.clip() &&
      viewer::rasterize_on_drawing_thread_for(state.clip()->frame_count(), scheduling.long_clip_frames);
  const std::unique_ptr<render::WindowContext> window = open_window(options, /*vsync=*/!script.bench());
  if (!window) return 1;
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
  const bool pace = present == render::PresentMode::Regions && script.frames() == 0;

  if (script.bench()) state.playback().set_playing(true);
  host.set_profile_gl(script.bench());
  BenchReport report;
  FrameLog frame_log;
  int status = 0;  // 1: the frame log could not be written (after the shutdown below, as always)
  int frame_index = 0;
  auto last = std::chrono::steady_clock::now();
  while (!glfwWindowShouldClose(handle)) {
    const auto start = std::chrono::steady_clock::now();
    glfwPollEvents();
    g_dropped.open_pending(state, ui);
    WeightChangeFigures weight_change;
    const bool weight_frame = script.before_frame(frame_index, state, ui, weight_change);

    ImGui_ImplGlfw_NewFrame();
    const double dt = std::chrono::duration<double>(start - last).count();
    last = start;
    const int fb_w = window->framebuffer_width(), fb_h = window->framebuffer_height();
    host.frame(fb_w, fb_h, frame_index == 0 ? 0.0 : dt);
    host.handle_requests(fb_w, fb_h);
    const double present_ms = present_frame(*window, host, present, fb_w, fb_h, script.bench());
    if (pace) std::this_thread::sleep_until(start + std::chrono::duration<double>(frame_period_s));
    if (script.bench()) {
      glFinish();
      const FrameFigures figures = host_figures(host, ms_since(start), present_ms);
      if (weight_frame) {
        weight_change.frame = figures;
        report.add_weight_change(weight_change);
      } else if (frame_index > 0) {  // frame 0 builds fonts and caches
        report.add_playing(figures);
      }
      frame_log.add(frame_index, weight_frame ? "weight-change" : frame_index == 0 ? "first" : "playing", figures,
                    state.run_pending(), start);
      script.after_frame(state, report, figures);
    }
    ++frame_index;
    if (script.done(frame_index)) break;
  }
  if (!ui.requests.message.empty() && script.frames() > 0) std::cout << ui.requests.message << "\n";
  if (script.bench()) {
    const std::string renderer = render::gl_renderer_string();
    // llvmpipe's rasterizer threads as the process has them, whoever chose their number.
    const int rasterizers = renderer.find("llvmpipe") != std::string::npos ? viewer::threads_named("llvmpipe-") : -1;
    const std::string setting =
        "renderer: " + renderer + "; present: " + (present == render::PresentMode::Regions ? "regions" : "swap") +
        (rasterizers >= 0 ? "; llvmpipe rasterizer threads: " + std::to_string(rasterizers) : "") +
        (drawing_thread_rasterizes ? "; LP_NUM_THREADS=0 (long clip)" : "");
    report.print(std::cout, state.clip() ? state.clip()->name : "-", window->framebuffer_width(),
                 window->framebuffer_height(), setting);
    if (!options.bench_frame_log.empty() && !frame_log.write(options.bench_frame_log)) status = 1;
  } else if (script.frames() > 0) {
    std::cout << "ran " << frame_index << " frames; clip " << (state.clip() ? state.clip()->path : "-") << "\n";
  }
  ImGui_ImplGlfw_Shutdown();
  return status;
}

}  // namespace

void register_view(CLI::App& app) {
  auto options = std::make_shared<ViewOptions>();
  CLI::App* view = app.add_subcommand("view", "Open the viewer window on a BVH clip");
  view->footer(
      std::string("Keys: Space play/pause, Left/Right step, Home/End first/last frame, PageUp/PageDown previous/next key.\n")
      + "Key editing: click a key marker on the timeline to pin or unpin it, K adds a key at the playhead,\n"
      "Delete removes the key there, Ctrl+Z / Ctrl+Shift+Z undo and redo key edits and weight changes\n"
      "(docs/viewer.md).\n"
      "Environment: started on a clip of " + std::to_string(viewer::RunScheduling{}.long_clip_frames) +
      " frames or more, the viewer sets LP_NUM_THREADS=0 (Mesa llvmpipe\n"
      "rasterizes on the drawing thread) unless it is set, leaving the other cores to the background runs\n"
      "(docs/cli.md).");
  view->add_option("file", options->file, "BVH file to open (later: drop one on the window or type its path in the field; of several dropped at once, the first that loads opens)");
  view->add_option("--bench-frames", options->bench_frames,
                   "Run N whole-UI frames while playing, print the median and slowest frame time in ms, exit")
      ->check(CLI::PositiveNumber);
  view->add_option("--bench-weight-changes", options->bench_weight_changes,
                   "With --bench-frames: move a joint-weight slider this many times, evenly spread (default 1), "
                   "each once the previous change's keys are shown; those frames and their runs (time to the new "
                   "keys, extraction, follow-up) are reported apart, then the slowest frame of all")
      ->check(CLI::NonNegativeNumber);
  view->add_option("--bench-frame-log", options->bench_frame_log,
                   "With --bench-frames: write every frame's figures to this CSV file (frame, kind: first, "
                   "playing or weight-change, the frame's ms and its parts' as the report names them, panel pixels "
                   "redrawn, run_pending: 1 while a background run is on, start_s: the frame's start in seconds on "
                   "CLOCK_MONOTONIC, as perf record -k CLOCK_MONOTONIC stamps a trace)");
  view->add_option("--frames", options->frames, "Play N frames of the UI, then exit (scripted runs, smoke test)")
      ->check(CLI::PositiveNumber);
  view->add_option("--then", options->then_open,
                   "With --frames/--bench-frames: open this second file half-way through");
  view->add_option("--screenshot", options->screenshot,
                   "With --frames/--bench-frames: save the last frame as this PNG");
  view->add_option("--width", options->width,
                   "Window width in pixels (default 1280; every control shows from 1024x600 up, the toolbar on "
                   "two rows below 1280)")->check(CLI::Range(320, 8192));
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
      // One line, as every other bad argument gets (cli_errors.hpp), naming what would have worked.
      std::string commands;
      for (const CLI::App* command : app.get_subcommands({}))
        commands += (commands.empty() ? "" : ", ") + command->get_name();
      std::cerr << "keyscope: \"" << *root_file << "\" is neither a command nor a file (commands: " << commands
                << "; keyscope --help lists them)\n";
      throw Exit{2};
    }
    ViewOptions direct;
    direct.file = *root_file;
    direct.motion = *root_motion;
    throw Exit{run_viewer(direct)};
  });
}

}  // namespace keyscope::cli
