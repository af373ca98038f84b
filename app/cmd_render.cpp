// `keyscope render FILE.bvh`: what the viewer window shows for a state, drawn offscreen through
// OSMesa (no display needed) and saved as a PNG.
#include <imgui.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "keyscope/render/image.hpp"
#include "keyscope/render/offscreen_context.hpp"
#include "viewer/library_bridge.hpp"
#include "viewer/viewer_host.hpp"
#include "viewer/viewer_state.hpp"

namespace keyscope::cli {

namespace {

struct RenderOptions {
  std::string file;
  int frame = 0;
  std::string size = "1280x720";
  std::string view = "full";
  std::string out;
  MotionOptions motion;
};

bool parse_size(const std::string& text, int& width, int& height) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos) return false;
  try {
    std::size_t used_w = 0, used_h = 0;
    width = std::stoi(text.substr(0, x), &used_w);
    height = std::stoi(text.substr(x + 1), &used_h);
    if (used_w != x || used_h != text.size() - x - 1) return false;
  } catch (const std::exception&) {
    return false;
  }
  return width >= 16 && height >= 16 && width <= 8192 && height <= 8192;
}

int run_render(const RenderOptions& options) {
  int width = 0, height = 0;
  if (!parse_size(options.size, width, height)) {
    std::cerr << "keyscope render: --size: expected WIDTHxHEIGHT (16..8192 each), found \"" << options.size << "\"\n";
    return 2;
  }
  viewer::ViewerState state(viewer::clip_file_loader(reading_of(options.motion)), viewer::library_extractor());
  if (!state.open(options.file)) {
    std::cerr << state.load_error() << "\n";
    return 2;
  }
  if (options.frame < 0 || options.frame >= state.clip()->frame_count()) {
    std::cerr << "keyscope render: --frame " << options.frame << ": the clip has frames 0 to "
              << state.clip()->frame_count() - 1 << "\n";
    return 2;
  }
  state.playback().seek(options.frame);
  viewer::UiState ui;
  ui.prefs.path_field = options.file;

  std::filesystem::path out = options.out;
  if (out.empty())
    out = std::filesystem::path(options.file).stem().string() + "-frame" + std::to_string(options.frame) +
          (options.view == "viewport" ? "-viewport" : "") + ".png";
  try {
    render::OffscreenContext context(width, height);
    viewer::ViewerHost host(state, ui);
    if (options.view == "viewport") {
      host.viewport_only(width, height);
    } else {
      // ImGui lays out on the first frames (auto-sized items, tables measure their columns):
      // the third frame is the one the window shows from then on.
      for (int i = 0; i < 3; ++i) host.frame(width, height, 0.0);
    }
    render::write_png(out, context.read_pixels());
  } catch (const std::exception& e) {
    std::cerr << "keyscope render: " << e.what() << "\n";
    return 1;
  }
  const auto& x = state.extraction();
  std::cout << "wrote " << std::filesystem::absolute(out).string() << " (" << width << "x" << height << ", "
            << options.view << ", frame " << options.frame << " of " << state.clip()->name << ", "
            << x.keys.size() << " key-frames by " << x.method << ")\n";
  return 0;
}

}  // namespace

void register_render(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* render = app.add_subcommand(
      "render", "Draw what the viewer shows for a clip offscreen (OSMesa, no display) into a PNG");
  render->add_option("file", options->file, "BVH file")->required();
  render->add_option("--frame", options->frame, "Frame to show (0-based, default 0)");
  render->add_option("--size", options->size,
                     "Picture size WIDTHxHEIGHT (default 1280x720; the window's layout at that size: every control "
                     "shows from 1024x600 up)")
      ->check([](const std::string& text) {
        int width = 0, height = 0;
        return parse_size(text, width, height) ? std::string()
                                               : "expected WIDTHxHEIGHT (16..8192 each), found \"" + text + "\"";
      });
  render->add_option("--view", options->view, "viewport: the 3D view alone; full: the whole UI with its panels (default)")
      ->check(CLI::IsMember({"viewport", "full"}));
  render->add_option("--out", options->out, "PNG to write (default FILE-frameN.png in the current folder)");
  add_motion_options(*render, options->motion);
  render->callback([options] { throw Exit{run_render(*options)}; });
}

}  // namespace keyscope::cli
