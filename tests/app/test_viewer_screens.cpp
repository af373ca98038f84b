// Screenshot tests of the viewer through OSMesa, against goldens in tests/golden/: the whole UI
// on a CMU clip (at 1280x720 and at 1024x600), each panel of it, the side-by-side and overlaid
// reconstruction, and the timeline after a weight change (added and removed keys marked).
// Pictures go to <build>/screenshots/.
// The pictures hold the layout; the panels' numbers are checked as the text the panels printed
// in the same frame (panel_text.hpp), against `keyscope extract --json` / `compare --json` of the
// same clip and settings or the viewer's state: a changed digit is a few pixels, under any
// picture tolerance.
// Refresh on purpose: KEYSCOPE_UPDATE_GOLDENS=1 ctest --test-dir build -R Screenshot
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <cstring>
#include <functional>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>
#include <string>

#include "cli_run.hpp"
#include "golden.hpp"
#include "panel_text.hpp"
#include "keyscope/render/offscreen_context.hpp"
#include "viewer/library_bridge.hpp"
#include "viewer/ui.hpp"
#include "viewer/viewer_host.hpp"
#include "viewer/viewer_state.hpp"

namespace kv = keyscope::viewer;
using keyscope::render::Image;
using keyscope::render::Tolerance;

namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
// Panels are text, lines and flat fills, exact under llvmpipe; their pictures keep the layout
// (a moved or missing widget), their numbers are checked as text. The whole UI includes the
// shaded viewport and gets the viewport's room: 0.2% of the pixels (1,843 of 1280x720; a limb
// drawn elsewhere moves more) may be off by more than 32 of 255 in a channel. Measured on
// llvmpipe: at most 1 such pixel, the same in 5 runs (3 of them beside other builds, load 7-9 on
// 2 cores).
const Tolerance kUiTolerance{16, 0.0002};
const Tolerance kViewportTolerance{32, 0.002};

const std::string kClip0101 = std::string(KEYSCOPE_CMU_DIR) + "/01_01.bvh";

// The viewer's panels (ImGui window names), for their printed text.
const char* const kPanels[] = {"##toolbar", "Joint weights (Eq. 1)", "Method and settings", "Threshold curve (Eq. 2)",
                               "##analysis", "Reconstruction", "Timeline", "##status"};

struct Shot {
  Image picture;
  kv::Layout layout;
  // Each panel's printed lines in the last frame (whole UI only), by window name.
  std::map<std::string, std::vector<std::string>> text;
};

// Opens a clip at a frame, lets `adjust` change the state, and renders the whole UI (or the
// viewport alone) as `keyscope render` does, at width x height.
Shot render_state(const std::string& path, int frame, bool full,
                  const std::function<void(kv::ViewerState&, kv::UiState&)>& adjust = {}, int width = kWidth,
                  int height = kHeight) {
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  EXPECT_TRUE(state.open(path)) << state.load_error();
  state.playback().seek(frame);
  kv::UiState ui;
  ui.prefs.path_field = path.substr(path.rfind('/') + 1);
  ui.prefs.hide_timings = true;
  if (adjust) adjust(state, ui);
  keyscope::render::OffscreenContext context(width, height);
  kv::ViewerHost host(state, ui);
  Shot shot;
  if (full) {
    for (int i = 0; i < 3; ++i) host.frame(width, height, 0.0);
    for (const char* panel : kPanels) shot.text[panel] = keyscope::test::printed_lines(panel);  // the host's context
  } else {
    host.viewport_only(width, height);
  }
  shot.picture = context.read_pixels();
  shot.layout = kv::compute_layout(static_cast<float>(width), static_cast<float>(height));
  return shot;
}

// printf, with each run of spaces made one (as panel_text.hpp joins a line's words).
std::string words(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  std::string out;
  for (const char* c = buffer; *c != '\0'; ++c)
    if (*c != ' ' || (!out.empty() && out.back() != ' ')) out += *c;
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// The JSON `keyscope ARGS` writes to stdout.
nlohmann::json keyscope_json(const std::string& args) {
  const keyscope::test::CliRun run = keyscope::test::run_keyscope(args, false);
  EXPECT_EQ(run.code, 0) << "keyscope " << args;
  return nlohmann::json::parse(run.out, nullptr, false);
}

// Whether `line` is one of the printed lines of a panel (which are listed on failure).
::testing::AssertionResult printed(const std::vector<std::string>& lines, const std::string& line) {
  if (std::find(lines.begin(), lines.end(), line) != lines.end()) return ::testing::AssertionSuccess();
  ::testing::AssertionResult failure = ::testing::AssertionFailure();
  failure << "no printed line \"" << line << "\"; the panel printed:";
  for (const std::string& l : lines) failure << "\n  " << l;
  return failure;
}

// The clusters table's visible rows (panel "##analysis", tab Clusters): the row of cluster i
// printed as the panel formats it, from the first row on; at least `min_rows` of them.
void expect_cluster_rows(const std::vector<std::string>& lines, const nlohmann::json& summary, std::size_t min_rows) {
  const auto header = std::find(lines.begin(), lines.end(), "# first last size key dispersion");
  ASSERT_NE(header, lines.end()) << "no clusters table header";
  std::size_t rows = 0;
  for (auto line = header + 1; line != lines.end() && rows < summary.size(); ++line, ++rows) {
    const nlohmann::json& c = summary[rows];
    EXPECT_EQ(*line, words("%d %d %d %d %d %.3f", static_cast<int>(rows), c["first"].get<int>(), c["last"].get<int>(),
                           c["size"].get<int>(), c["key_frame"].get<int>(), c["dispersion"].get<double>()))
        << "cluster " << rows;
  }
  EXPECT_GE(rows, min_rows) << "rows of the clusters table printed";
}

Image crop(const Image& image, const kv::PixelRect& r) {
  const int x0 = static_cast<int>(r.x), y0 = static_cast<int>(r.y);
  const int w = std::min(static_cast<int>(r.width), image.width - x0);
  const int h = std::min(static_cast<int>(r.height), image.height - y0);
  Image out(w, h);
  for (int y = 0; y < h; ++y)
    std::memcpy(out.pixel(0, y), image.pixel(x0, y0 + y), static_cast<std::size_t>(w) * 4);
  return out;
}

}  // namespace

TEST(ScreenshotViewer, WholeUiAndEachPanel) {
  std::vector<std::string> joint_names;
  std::vector<double> joint_weights;
  const Shot shot = render_state(kClip0101, 400, true, [&](kv::ViewerState& state, kv::UiState&) {
    for (const auto& joint : state.clip()->motion.joints) joint_names.push_back(joint.name);
    joint_weights = state.request().joint_weights;
  });
  ASSERT_EQ(shot.picture.width, kWidth);
  EXPECT_MATCHES_GOLDEN(shot.picture, "viewer_full_01_01_f400", kViewportTolerance);
  EXPECT_MATCHES_GOLDEN(crop(shot.picture, shot.layout.toolbar), "viewer_panel_toolbar", kUiTolerance);
  EXPECT_MATCHES_GOLDEN(crop(shot.picture, shot.layout.left), "viewer_panel_weights_method", kUiTolerance);
  EXPECT_MATCHES_GOLDEN(crop(shot.picture, shot.layout.right), "viewer_panel_threshold_clusters_reconstruction",
                        kUiTolerance);
  EXPECT_MATCHES_GOLDEN(crop(shot.picture, shot.layout.timeline), "viewer_panel_timeline", kUiTolerance);

  // The results the panels print, against `keyscope extract --json` of the same clip with the
  // same (default) settings, formatted as the panel formats them (the axis ticks and the sliders'
  // own values are the pictures').
  const nlohmann::json x = keyscope_json("extract " + kClip0101 + " --json -");
  ASSERT_FALSE(x.is_discarded());
  const int frames = x["frames"].get<int>();
  const double frame_time = x["frame_time"].get<double>();
  const nlohmann::json& error = x["error"];
  const double unit_cm = error["unit_cm"].get<double>();
  const std::vector<double> frame_error = error["per_frame_position_mean"].get<std::vector<double>>();
  const nlohmann::json& clusters = x["cluster_summary"];
  const auto& text = shot.text;

  // Toolbar: the frame, the last frame and the time; the path field; the speed.
  ASSERT_EQ(text.at("##toolbar").size(), 1u);
  EXPECT_EQ(text.at("##toolbar")[0],
            words("KeyScope 01_01.bvh Open |< Play >| speed 1.0x Loop frame %d / %d  %.3f s Export keys keyframes.json "
                  "Screenshot",
                  400, frames - 1, 400 * frame_time));
  // Method panel: the results table.
  const auto& method = text.at("Method and settings");
  EXPECT_TRUE(printed(method, words("key-frames %d", x["key_count"].get<int>())));
  EXPECT_TRUE(printed(method, words("compression %.1f %%", 100.0 * x["key_count"].get<double>() / frames)));
  EXPECT_TRUE(printed(method, words("E (Eq. 7) %.4f", error["eq7"].get<double>())));
  EXPECT_TRUE(printed(method, words("pos. error mean %.2f cm", error["position_mean_cm"].get<double>())));
  EXPECT_TRUE(printed(method, words("pos. error max %.2f cm", error["position_max_cm"].get<double>())));
  EXPECT_TRUE(printed(method, words("clusters %d", static_cast<int>(clusters.size()))));
  EXPECT_TRUE(printed(method, "0 - + keys (0: auto)"));
  EXPECT_EQ(keyscope::test::line_starting(method, "time"), "") << "timings are hidden in screenshots";
  // Weights panel: the visible rows are the joints in order with their weights.
  const auto& weights = text.at("Joint weights (Eq. 1)");
  ASSERT_GE(weights.size(), 3u + 5u);
  EXPECT_EQ(weights[1], "Hierarchy Equal No fingers");
  for (std::size_t row = 2; row < weights.size(); ++row)
    EXPECT_EQ(weights[row], words("%s %.2f", joint_names.at(row - 2).c_str(), joint_weights.at(row - 2)));
  // Threshold panel: T and D_T of Eq. 2.
  EXPECT_TRUE(printed(text.at("Threshold curve (Eq. 2)"),
                      words("min at T = %d   D_T = %.3f", x["threshold"]["T"].get<int>(), x["threshold"]["D_T"].get<double>())));
  // Clusters tab: the count in its title and the visible rows of the table.
  EXPECT_TRUE(printed(text.at("##analysis"), words("Clusters (%d) Compare methods", static_cast<int>(clusters.size()))));
  expect_cluster_rows(text.at("##analysis"), clusters, 8);
  // Reconstruction: this frame's mean joint error.
  EXPECT_TRUE(printed(text.at("Reconstruction"),
                      words("this frame: %.2f cm mean joint error", frame_error.at(400) * unit_cm)));
  // Timeline: the error curve's scale is the clip's worst frame (the panel keeps it as a float).
  const double worst = *std::max_element(frame_error.begin(), frame_error.end()) * unit_cm;
  EXPECT_TRUE(printed(text.at("Timeline"), words("%.1f", static_cast<double>(static_cast<float>(worst)))));
  // Status line: the clip.
  EXPECT_EQ(text.at("##status"), std::vector<std::string>{words("01_01.bvh   %d frames   %.0f fps   %d joints", frames,
                                                                1.0 / frame_time, static_cast<int>(joint_names.size()))});
}

// At a laptop's 1024x600: the toolbar on two rows, the columns at their least widths, every
// control and label whole (test_viewer_layout.cpp checks that on ImGui's measures).
TEST(ScreenshotViewer, WholeUiAt1024x600) {
  const Shot shot = render_state(kClip0101, 400, true, {}, 1024, 600);
  ASSERT_EQ(shot.picture.width, 1024);
  ASSERT_EQ(shot.picture.height, 600);
  EXPECT_EQ(shot.layout.toolbar_rows, 2);
  EXPECT_MATCHES_GOLDEN(shot.picture, "viewer_full_01_01_f400_1024x600", kViewportTolerance);
}

TEST(ScreenshotViewer, SideBySideAndOverlaidReconstruction) {
  const Shot side = render_state(kClip0101, 400, false, [](kv::ViewerState&, kv::UiState& ui) {
    ui.prefs.scene.reconstruction_view = kv::ReconstructionView::SideBySide;
  });
  EXPECT_MATCHES_GOLDEN(side.picture, "viewer_side_by_side_01_01_f400", kViewportTolerance);
  const Shot overlay = render_state(kClip0101, 400, false, [](kv::ViewerState&, kv::UiState& ui) {
    ui.prefs.scene.reconstruction_view = kv::ReconstructionView::Overlay;
  });
  EXPECT_MATCHES_GOLDEN(overlay.picture, "viewer_overlay_01_01_f400", kViewportTolerance);
}

TEST(ScreenshotViewer, TimelineMarksKeysAddedAndRemovedByAWeightChange) {
  const Shot shot = render_state(kClip0101, 1000, true, [](kv::ViewerState& state, kv::UiState&) {
    state.apply_weight_preset(kv::WeightPreset::Equal);
    state.select_cluster(3);
    ASSERT_FALSE(state.added_keys().empty() && state.removed_keys().empty());
  });
  EXPECT_MATCHES_GOLDEN(crop(shot.picture, shot.layout.timeline), "viewer_timeline_weight_change", kUiTolerance);
  // The numbers of the new result are `keyscope extract --weights equal`'s, the toolbar's frame
  // the one seeked to.
  const nlohmann::json x = keyscope_json("extract " + kClip0101 + " --weights equal --json -");
  ASSERT_FALSE(x.is_discarded());
  const nlohmann::json& error = x["error"];
  const std::vector<double> frame_error = error["per_frame_position_mean"].get<std::vector<double>>();
  const double worst = *std::max_element(frame_error.begin(), frame_error.end()) * error["unit_cm"].get<double>();
  EXPECT_TRUE(printed(shot.text.at("Timeline"), words("%.1f", static_cast<double>(static_cast<float>(worst)))));
  const auto& method = shot.text.at("Method and settings");
  EXPECT_TRUE(printed(method, words("key-frames %d", x["key_count"].get<int>())));
  EXPECT_TRUE(printed(method, words("E (Eq. 7) %.4f", error["eq7"].get<double>())));
  EXPECT_TRUE(printed(method, words("pos. error max %.2f cm", error["position_max_cm"].get<double>())));
  EXPECT_TRUE(printed(shot.text.at("Threshold curve (Eq. 2)"),
                      words("min at T = %d   D_T = %.3f", x["threshold"]["T"].get<int>(), x["threshold"]["D_T"].get<double>())));
  expect_cluster_rows(shot.text.at("##analysis"), x["cluster_summary"], 8);
  EXPECT_NE(shot.text.at("##toolbar").at(0).find(words("frame 1000 / %d", x["frames"].get<int>() - 1)), std::string::npos)
      << shot.text.at("##toolbar").at(0);
}

// Keys edited by hand: two pinned (gold, a disc on the tip) and one added (cyan), apart from the
// found keys (cluster colours). The figures are those of `keyscope extract --pin` on the three.
TEST(ScreenshotViewer, TimelineMarksPinnedAndAddedKeys) {
  std::string pins;
  const Shot shot = render_state(kClip0101, 1500, true, [&](kv::ViewerState& state, kv::UiState&) {
    const auto keys = state.extraction().keys;
    ASSERT_GE(keys.size(), 20u);
    state.toggle_pin(keys[6]);
    state.toggle_pin(keys[14]);
    const int added = (keys[10] + keys[11]) / 2;
    ASSERT_GT(keys[11] - keys[10], 2);
    state.playback().seek(added);
    state.add_key_at_playhead();
    state.playback().seek(1500);
    ASSERT_EQ(state.edits().pinned.size(), 2u);
    ASSERT_EQ(state.edits().added.size(), 1u);
    const auto forced = state.edits().forced();
    for (const int f : forced) {
      if (!pins.empty()) pins += ',';
      pins += std::to_string(f);
    }
  });
  EXPECT_MATCHES_GOLDEN(crop(shot.picture, shot.layout.timeline), "viewer_timeline_key_edits", kUiTolerance);
  const nlohmann::json x = keyscope_json("extract " + kClip0101 + " --pin " + pins + " --json -");
  ASSERT_FALSE(x.is_discarded());
  const auto& method = shot.text.at("Method and settings");
  EXPECT_TRUE(printed(method, words("key-frames %d", x["key_count"].get<int>())));
  EXPECT_TRUE(printed(method, words("E (Eq. 7) %.4f", x["error"]["eq7"].get<double>())));
}

TEST(ScreenshotViewer, ABadFileShowsItsErrorAndKeepsTheClip) {
  std::string load_error;
  const Shot shot = render_state(kClip0101, 0, true, [&](kv::ViewerState& state, kv::UiState&) {
    EXPECT_FALSE(state.open("/no/such/clip.bvh"));
    load_error = state.load_error();
  });
  EXPECT_MATCHES_GOLDEN(crop(shot.picture, shot.layout.status), "viewer_status_load_error", kUiTolerance);
  // The clip stays (its line first), then the reader's message for the bad file and its button.
  ASSERT_NE(load_error.find("/no/such/clip.bvh"), std::string::npos) << load_error;
  EXPECT_EQ(shot.text.at("##status"),
            std::vector<std::string>{words("01_01.bvh 2752 frames 120 fps 31 joints %s dismiss", load_error.c_str())});
}

// The host redraws only the panels whose draw lists changed into a layer of its own and copies
// it around the viewport. After a run of changes (another frame, a selected cluster, another
// method, the overlaid view), the window must show exactly what a fresh host draws for the same
// state in one go, and a frame with nothing changed must redraw nothing.
TEST(ScreenshotViewer, CachedPanelLayerShowsWhatAFreshFrameShows) {
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  ASSERT_TRUE(state.open(kClip0101)) << state.load_error();
  state.playback().seek(400);
  kv::UiState ui;
  ui.prefs.path_field = "01_01.bvh";
  ui.prefs.hide_timings = true;
  keyscope::render::OffscreenContext context(kWidth, kHeight);
  // What a host of its own draws for the state now (it leaves the context's picture to us).
  const auto fresh_picture = [&] {
    kv::UiState same = ui;
    kv::ViewerHost fresh(state, same);
    for (int i = 0; i < 3; ++i) fresh.frame(kWidth, kHeight, 0.0);
    return context.read_pixels();
  };
  const auto expect_same = [&](const Image& cached, const char* when) {
    const Image fresh = fresh_picture();
    const keyscope::render::ImageComparison same = keyscope::render::compare_images(cached, fresh, {0, 0.0});
    EXPECT_TRUE(same.passed) << when << ": " << same.summary;
    if (!same.passed) {
      keyscope::render::write_png(keyscope::test::screenshot_dir() / (std::string("viewer_cached_") + when + ".png"), cached);
      keyscope::render::write_png(keyscope::test::screenshot_dir() / (std::string("viewer_fresh_") + when + ".png"), fresh);
    }
  };
  kv::ViewerHost host(state, ui);
  for (int i = 0; i < 3; ++i) host.frame(kWidth, kHeight, 0.0);
  host.frame(kWidth, kHeight, 0.0);
  EXPECT_EQ(host.last_redrawn_pixels(), 0) << "a frame without any change redrew panels";
  state.playback().seek(1700);
  host.frame(kWidth, kHeight, 0.0);
  EXPECT_GT(host.last_redrawn_pixels(), 0);
  EXPECT_LT(host.last_redrawn_pixels(), kWidth * kHeight / 4) << "playing should redraw a few boxes only";
  expect_same(context.read_pixels(), "seek");
  host.frame(kWidth, kHeight, 0.0);  // the fresh host drew over the picture: draw it again
  state.select_cluster(5);
  host.frame(kWidth, kHeight, 0.0);
  state.set_method("uniform");
  ui.prefs.scene.reconstruction_view = kv::ReconstructionView::Overlay;
  host.frame(kWidth, kHeight, 0.0);
  host.frame(kWidth, kHeight, 0.0);
  expect_same(context.read_pixels(), "changes");

  // A weight change under the paper's method: every panel changes a little (one slider, numbers,
  // the timeline's markers and error curve, the threshold curve, the cluster table), and the
  // host redraws only the boxes of the triangles that changed. Measured here (01_01): 159,596 of
  // 921,600 pixels (whole draw lists' boxes covered 889,600 on 01_03, about 165,000 now); the
  // bound leaves twice as much.
  state.set_method("isodata");
  ui.prefs.scene.reconstruction_view = kv::ReconstructionView::SideBySide;
  for (int i = 0; i < 2; ++i) host.frame(kWidth, kHeight, 0.0);
  const int joint = kv::first_turning_joint(state.clip()->motion);
  ASSERT_GE(joint, 0);
  state.set_joint_weight(joint, state.request().joint_weights[static_cast<std::size_t>(joint)] * 0.5);
  ASSERT_FALSE(state.added_keys().empty() && state.removed_keys().empty()) << "the weight change moved no key";
  host.frame(kWidth, kHeight, 0.0);
  const long long weight_pixels = host.last_redrawn_pixels();
  std::cout << "weight change: " << weight_pixels << " of " << kWidth * kHeight << " panel pixels redrawn\n";
  EXPECT_GT(weight_pixels, 0);
  EXPECT_LT(weight_pixels, kWidth * kHeight / 3) << "a weight change should redraw what changed, not whole panels";
  expect_same(context.read_pixels(), "weight");
  host.frame(kWidth, kHeight, 0.0);
  state.apply_weight_preset(kv::WeightPreset::NoFingersAndThumbs);
  host.frame(kWidth, kHeight, 0.0);
  expect_same(context.read_pixels(), "preset");
}

// The comparison panel after "Compare methods": every method at the shown count.
TEST(ScreenshotViewer, ComparisonPanel) {
  const Shot shot = render_state(kClip0101, 400, true, [](kv::ViewerState& state, kv::UiState& ui) {
    state.compare_methods();
    ASSERT_TRUE(state.comparison_current());
    ui.requests.select_analysis_tab = 1;
  });
  EXPECT_MATCHES_GOLDEN(crop(shot.picture, shot.layout.clusters), "viewer_panel_compare_methods", kUiTolerance);
  // Each method's row as `keyscope compare --keys N` measures it at the shown count N (ISODATA at
  // its own count, which is N here), in the panel's order and formats.
  const auto& lines = shot.text.at("##analysis");
  const auto header = std::find(lines.begin(), lines.end(), "method keys E mean max SSE/opt");
  ASSERT_NE(header, lines.end()) << "no comparison table";
  ASSERT_TRUE(printed(lines, "Compare methods each at 113 keys; on demand"));
  const nlohmann::json compared = keyscope_json("compare " + kClip0101 + " --keys 113 --json -");
  ASSERT_FALSE(compared.is_discarded());
  std::map<std::string, nlohmann::json> by_method{{"isodata", compared["isodata"]}};
  for (const nlohmann::json& m : compared["counts"][0]["methods"]) by_method[m["method"].get<std::string>()] = m;
  std::size_t rows = 0;
  for (auto line = header + 1; line != lines.end(); ++line, ++rows) {
    const std::string method = line->substr(0, line->find(' '));
    ASSERT_EQ(by_method.count(method), 1u) << "a row of no method of compare: " << *line;
    const nlohmann::json& m = by_method.at(method);
    const nlohmann::json& e = m["error"];
    EXPECT_EQ(*line, words("%s %d %.3f %.2f %.1f %.2f", method.c_str(), m["key_count"].get<int>(), e["eq7"].get<double>(),
                           e["position_mean_cm"].get<double>(), e["position_max_cm"].get<double>(),
                           m["ratio_to_optimal"].get<double>()));
  }
  EXPECT_EQ(rows, by_method.size()) << "every method of compare, once";
}

// `keyscope render` end to end: the built command draws through OSMesa what the viewer draws for
// that state: the viewport alone exactly the viewer's viewport (side by side, the default), the
// whole UI the same timeline and analysis column (the method panel's wall time and the path field
// differ by design). Each of its pictures has a golden of its own (keyscope_render_*), so that a
// refresh of the goldens does not make one test's picture the other's reference.
// Its pictures: <build>/screenshots/keyscope_render_01_01_f400_{viewport,full}.png.
TEST(ScreenshotViewer, KeyscopeRenderDrawsWhatTheViewerDraws) {
  const std::filesystem::path dir = keyscope::test::screenshot_dir();
  std::filesystem::create_directories(dir);
  const Shot viewer_viewport = render_state(kClip0101, 400, false, [](kv::ViewerState&, kv::UiState& ui) {
    ui.prefs.scene.reconstruction_view = kv::ReconstructionView::SideBySide;
  });
  const Shot viewer_full = render_state(kClip0101, 400, true);
  const kv::Layout layout = kv::compute_layout(kWidth, kHeight);
  const auto same = [](const Image& a, const Image& b) {
    return keyscope::render::compare_images(a, b, Tolerance{0, 0.0});
  };
  for (const char* view : {"viewport", "full"}) {
    const std::string name = std::string("keyscope_render_01_01_f400_") + view;
    const std::filesystem::path out = dir / (name + ".png");
    std::filesystem::remove(out);
    const keyscope::test::CliRun run = keyscope::test::run_keyscope(
        "render " + kClip0101 + " --frame 400 --size 1280x720 --view " + view + " --out " + out.string(), true);
    ASSERT_EQ(run.code, 0) << run.out;
    EXPECT_NE(run.out.find(out.string()), std::string::npos) << "it should say where the picture is: " << run.out;
    const Image picture = keyscope::render::read_png(out);
    ASSERT_EQ(picture.width, kWidth);
    ASSERT_EQ(picture.height, kHeight);
    if (std::string(view) == "viewport") {
      const auto comparison = same(picture, viewer_viewport.picture);
      EXPECT_TRUE(comparison.passed) << "not the viewer's viewport: " << comparison.summary;
      EXPECT_MATCHES_GOLDEN(picture, name, kViewportTolerance);
    } else {
      for (const auto& [part, rect] : {std::pair{"timeline", layout.timeline}, std::pair{"analysis_column", layout.right}}) {
        const auto comparison = same(crop(picture, rect), crop(viewer_full.picture, rect));
        EXPECT_TRUE(comparison.passed) << "not the viewer's " << part << ": " << comparison.summary;
        EXPECT_MATCHES_GOLDEN(crop(picture, rect), name + "_" + part, kUiTolerance);
      }
    }
  }
}
