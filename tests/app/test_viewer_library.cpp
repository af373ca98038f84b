// The viewer's state on the real reader and extraction library, on real CMU clips: the key set
// the viewer shows is the one the library gives for the same settings, a weight change changes
// it as the library says, and a file that does not read leaves the current clip in place.
#include <gtest/gtest.h>
#ifdef __linux__
#include <pthread.h>
#endif
#include "keyscope/extract/methods.hpp"
#include "cli_run.hpp"
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "keyscope/base/parallel.hpp"
#include "keyscope/extract/isodata.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/clip.hpp"
#include "analysis/run.hpp"
#include "analysis/run_json.hpp"
#include "viewer/core_sharing.hpp"
#include "viewer/library_bridge.hpp"
#include "viewer/viewer_state.hpp"

namespace kv = keyscope::viewer;
namespace kb = keyscope::base;
namespace kx = keyscope::extract;

namespace {

const std::string kClip0101 = std::string(KEYSCOPE_CMU_DIR) + "/01_01.bvh";
const std::string kBoxing = std::string(KEYSCOPE_CMU_DIR) + "/Boxing_Toes.bvh";

kb::MotionData library_input(const std::string& path) {
  auto read = keyscope::motion::read_bvh_file(path);
  EXPECT_TRUE(read.ok());
  return keyscope::motion::to_motion_data(*read.clip);
}

kx::Settings custom_settings(const kb::MotionData& motion, const std::vector<double>& weights) {
  kx::Settings settings;
  settings.weights = kx::WeightScheme::Custom;
  settings.unnamed_weight = 0.0;
  for (std::size_t j = 0; j < motion.joints.size(); ++j)
    settings.custom_weights.emplace_back(motion.joints[j].name, weights[j]);
  settings.skip_leading_frames = kx::leading_tpose_frames(motion);  // --tpose auto
  return settings;
}

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(ViewerLibrary, OpenedClipShowsTheLibrarysHierarchyKeys) {
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  ASSERT_TRUE(state.open(kClip0101)) << state.load_error();
  const kv::LoadedClip& clip = *state.clip();
  EXPECT_EQ(clip.frame_count(), 2752);
  EXPECT_EQ(clip.positions.rows(), 2752);
  EXPECT_EQ(clip.positions.cols(), 3 * clip.point_count());
  ASSERT_TRUE(state.extraction().error.empty()) << state.extraction().error;

  // The default preset is the library's hierarchy weighting (Eq. 1, docs/paper-readings.md §1).
  // Like `keyscope extract`'s default (--tpose auto), the T-pose frame 0 stays out of the
  // clustering, so the threshold is not the degenerate T = 1 its step to frame 1 would give.
  const kb::MotionData motion = library_input(kClip0101);
  kx::Settings defaults;
  defaults.skip_leading_frames = kx::leading_tpose_frames(motion);
  EXPECT_EQ(defaults.skip_leading_frames, 1);
  const kx::ExtractionResult expected = kx::extract_isodata(motion, defaults);
  EXPECT_GT(state.extraction().threshold_T, 1);
  EXPECT_EQ(state.extraction().keys, expected.keys);
  EXPECT_EQ(state.extraction().cluster_of_frame, expected.cluster);
  EXPECT_EQ(state.extraction().threshold_T, expected.threshold.T);
  EXPECT_EQ(state.extraction().clusters.size(), expected.clusters.size());
  // The reconstruction is exact at the keys, so the error curve is zero there.
  for (int key : state.extraction().keys) EXPECT_NEAR(state.extraction().frame_error_cm.at(key), 0.0, 1e-6);
  EXPECT_TRUE(std::isfinite(state.extraction().eq7));
  EXPECT_GT(state.extraction().position_mean_cm, 0.0);
}

TEST(ViewerLibrary, AWeightChangeChangesTheKeysAsTheLibrarySays) {
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  ASSERT_TRUE(state.open(kClip0101)) << state.load_error();
  const kb::KeySet before = state.extraction().keys;

  // Weigh only the root: the keys follow the root's rotation alone. Each change runs at once.
  const int joints = static_cast<int>(state.clip()->motion.joints.size());
  const int runs_before = state.extraction_count();
  for (int j = 1; j + 1 < joints; ++j) state.set_joint_weight(j, 0.0);
  const kb::KeySet second_last = state.extraction().keys;
  state.set_joint_weight(joints - 1, 0.0);
  EXPECT_EQ(state.extraction_count(), runs_before + joints - 1);
  const std::vector<double> weights = state.request().joint_weights;
  EXPECT_DOUBLE_EQ(weights[0], 1.0);

  const kb::MotionData motion = library_input(kClip0101);
  const kx::ExtractionResult expected = kx::extract_isodata(motion, custom_settings(motion, weights));
  EXPECT_EQ(state.extraction().keys, expected.keys);
  EXPECT_NE(state.extraction().keys, before);
  // Added and removed are the differences against the result before this last change.
  EXPECT_EQ(state.added_keys(), kv::key_difference(expected.keys, second_last));
  EXPECT_EQ(state.removed_keys(), kv::key_difference(second_last, expected.keys));

  // No fingers and thumbs: the library with those joints at zero.
  state.apply_weight_preset(kv::WeightPreset::NoFingersAndThumbs);
  const auto& names = state.clip()->motion.joints;
  for (int j = 0; j < joints; ++j)
    if (kv::is_finger_or_thumb(names[j].name)) {
      EXPECT_EQ(state.request().joint_weights[j], 0.0) << names[j].name;
    }
  const kx::ExtractionResult no_fingers =
      kx::extract_isodata(motion, custom_settings(motion, state.request().joint_weights));
  EXPECT_EQ(state.extraction().keys, no_fingers.keys);
}

TEST(ViewerLibrary, ABadFileLeavesTheCurrentClipInPlace) {
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  ASSERT_TRUE(state.open(kBoxing)) << state.load_error();
  state.playback().seek(100);
  const kb::KeySet keys = state.extraction().keys;

  const auto bad = write_temp("keyscope_viewer_bad.bvh",
                              "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition\n}\n");
  EXPECT_FALSE(state.open(bad.string()));
  EXPECT_EQ(state.clip()->path, kBoxing);
  EXPECT_EQ(state.frame(), 100);
  EXPECT_EQ(state.extraction().keys, keys);
  // The reader's message: the file and the line of the fault.
  EXPECT_NE(state.load_error().find(bad.filename().string()), std::string::npos) << state.load_error();
  EXPECT_NE(state.load_error().find(":5:"), std::string::npos) << state.load_error();

  EXPECT_FALSE(state.open("/no/such/file.bvh"));
  EXPECT_EQ(state.clip()->path, kBoxing);
  std::filesystem::remove(bad);
}

TEST(ViewerLibrary, FingerAndThumbNames) {
  EXPECT_TRUE(kv::is_finger_or_thumb("LeftFingerBase"));
  EXPECT_TRUE(kv::is_finger_or_thumb("RThumb"));
  EXPECT_TRUE(kv::is_finger_or_thumb("LeftHandIndex1"));
  EXPECT_FALSE(kv::is_finger_or_thumb("LeftHand"));
  EXPECT_FALSE(kv::is_finger_or_thumb("Spine1"));
}

TEST(ViewerLibrary, ReusedReconstructionEqualsAFreshOne) {
  // After a change, the reconstruction's positions (partly reused from the previous result) are
  // those of forward kinematics on the whole reconstruction.
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  ASSERT_TRUE(state.open(kClip0101)) << state.load_error();
  state.set_joint_weight(3, 0.0);
  state.set_joint_weight(5, 0.0);
  state.set_interpolation(kx::Interpolation::Slerp);
  state.set_joint_weight(7, 0.0);
  const kv::LoadedClip& clip = *state.clip();
  for (auto interpolation : {kx::Interpolation::Slerp}) {
    const kb::ChannelMatrix rebuilt = kx::reconstruct(clip.motion, state.extraction().keys, interpolation);
    const kv::PositionMatrix fresh = keyscope::analysis::positions_of(clip, rebuilt);
    ASSERT_EQ(fresh.rows(), state.extraction().reconstruction().rows());
    EXPECT_LT((fresh - state.extraction().reconstruction()).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(ViewerLibrary, LinearReconstructionIsTheLibrarysBitForBitAfterReuse) {
  // Linear: the viewer's positions (reused segments, recomputed segments, copied key rows) are
  // those `keyscope extract` measures (analysis::reconstruction_positions of the whole key set, no previous run), bit
  // for bit, and so are its error figures.
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  ASSERT_TRUE(state.open(kClip0101)) << state.load_error();
  state.set_joint_weight(3, 0.0);
  state.set_joint_weight(5, 0.5);
  state.set_joint_weight(7, 0.0);
  ASSERT_GT(state.added_keys().size() + state.removed_keys().size(), 0u);
  const kv::LoadedClip& clip = *state.clip();
  const kb::KeySet& keys = state.extraction().keys;
  const kv::PositionMatrix library =
      keyscope::analysis::reconstruction_positions(clip, keys, kx::reconstruct(clip.motion, keys), kx::Interpolation::Linear);
  const kv::PositionMatrix& viewer = state.extraction().reconstruction();
  ASSERT_EQ(library.rows(), viewer.rows());
  ASSERT_EQ(library.cols(), viewer.cols());
  EXPECT_EQ(std::memcmp(library.data(), viewer.data(), static_cast<std::size_t>(library.size()) * sizeof(double)), 0);
  const keyscope::analysis::Run run = keyscope::analysis::measure(clip, keyscope::analysis::Request{}, "isodata", keys, 0.0);
  EXPECT_EQ(run.position.mean_cm(), state.extraction().position_mean_cm);
  EXPECT_EQ(run.position.max_cm(), state.extraction().position_max_cm);
}

namespace {

// Runs the built keyscope and returns the bytes of the JSON it wrote.
std::string extract_json_text(const std::string& args) {
  const std::filesystem::path out = std::filesystem::path(KEYSCOPE_BINARY_DIR) / "viewer_export_check.json";
  const keyscope::test::CliRun run = keyscope::test::run_keyscope("extract " + args + " --json " + out.string(), false);
  EXPECT_EQ(run.code, 0) << args;
  std::ifstream in(out, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

nlohmann::json extract_json(const std::string& args) {
  return nlohmann::json::parse(extract_json_text(args), nullptr, false);
}

// The text with the wall time's value (the one field two runs cannot share) blanked.
std::string without_time(const std::string& text) {
  return std::regex_replace(text, std::regex(R"("time_ms": [-+.0-9eE]+)"), "\"time_ms\": 0");
}

}  // namespace

// "Export keys" writes what `keyscope extract --json` writes for the same clip and settings:
// the same writer (analysis::to_json) on the same run, so the same bytes but the wall time.
TEST(ViewerLibrary, KeyExportIsExactlyWhatKeyscopeExtractWrites) {
  const std::string path = keyscope::test::cmu("01_01.bvh");
  for (const char* method : {"isodata", "uniform"}) {
    kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
    ASSERT_TRUE(state.open(path));
    state.set_method(method);
    nlohmann::json exported = nlohmann::json::parse(state.export_json(), nullptr, false);
    nlohmann::json written = extract_json(path + " --method " + method);
    ASSERT_FALSE(exported.is_discarded());
    ASSERT_FALSE(written.is_discarded());
    EXPECT_EQ(exported["keys"], state.extraction().keys);
    exported["time_ms"] = 0.0;
    written["time_ms"] = 0.0;
    for (const auto& [key, value] : written.items())
      EXPECT_EQ(exported[key], value) << method << ": field " << key << " differs";
    EXPECT_EQ(exported.size(), written.size()) << method;
    EXPECT_EQ(without_time(state.export_json()), without_time(extract_json_text(path + " --method " + method)))
        << method << ": the bytes differ";
  }
  // A preset other than the default: the same as --weights equal.
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  ASSERT_TRUE(state.open(path));
  state.apply_weight_preset(kv::WeightPreset::Equal);
  nlohmann::json exported = nlohmann::json::parse(state.export_json());
  nlohmann::json written = extract_json(path + " --weights equal");
  exported["time_ms"] = 0.0;
  written["time_ms"] = 0.0;
  EXPECT_EQ(exported, written);
  EXPECT_EQ(without_time(state.export_json()), without_time(extract_json_text(path + " --weights equal")));
}

// The error budget's slider picks what `keyscope batch --max-error` picks, and meets it.
TEST(ViewerLibrary, AnErrorBudgetGivesTheKeysOfBatchMaxError) {
  const std::string path = keyscope::test::cmu("01_01.bvh");
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  ASSERT_TRUE(state.open(path));
  const std::size_t paper_keys = state.extraction().keys.size();
  state.set_error_budget(3.0, false);
  const kv::ExtractionView& x = state.extraction();
  ASSERT_TRUE(x.error.empty()) << x.error;
  EXPECT_EQ(x.method, "budget");
  EXPECT_LE(x.position_max_cm, 3.0 + 1e-9);
  EXPECT_NE(x.keys.size(), paper_keys);
  const std::filesystem::path out = std::filesystem::path(KEYSCOPE_BINARY_DIR) / "viewer_budget_check";
  std::filesystem::remove_all(out);
  const keyscope::test::CliRun run =
      keyscope::test::run_keyscope("batch " + path + " --max-error 3cm --force --out " + out.string(), false);
  ASSERT_EQ(run.code, 0) << run.out;
  std::ifstream in(out / "01_01.json");
  const nlohmann::json batch = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(batch.is_discarded());
  EXPECT_EQ(batch["keys"], x.keys);

  // In degrees: no rotation channel of the reconstruction is off by more than the budget.
  state.set_error_budget(4.0, true);
  const kv::ExtractionView& d = state.extraction();
  const keyscope::base::MotionData& motion = state.clip()->motion;
  const keyscope::base::ChannelMatrix rebuilt =
      keyscope::extract::reconstruct(motion, d.keys, keyscope::extract::Interpolation::Linear);
  double worst = 0.0;
  for (int column : motion.rotation_columns())
    for (int f = 0; f < motion.frame_count(); ++f)
      worst = std::max(worst, std::abs(motion.channels(f, column) - rebuilt(f, column)));
  EXPECT_LE(worst, 4.0 + 1e-9);
  EXPECT_GT(d.keys.size(), 2u);
  state.set_error_budget(0.0, false);
  EXPECT_EQ(state.extraction().keys.size(), paper_keys);
}

// The comparison panel: every method of the library at the shown count, each one's squared error
// over the optimum's (1 for the optimum, at least 1 for the others at the same count).
TEST(ViewerLibrary, TheComparisonHasEveryMethodWithTheOptimumAsItsFloor) {
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  ASSERT_TRUE(state.open(keyscope::test::cmu("01_01.bvh")));
  state.set_method("uniform");
  const int count = static_cast<int>(state.extraction().keys.size());
  state.compare_methods();
  ASSERT_TRUE(state.comparison_current());
  const auto& rows = state.comparison();
  ASSERT_EQ(rows.size(), state.methods().size());
  bool saw_optimal = false;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const kv::MethodComparison& row = rows[i];
    EXPECT_EQ(row.method, state.methods()[i]);
    ASSERT_TRUE(row.error.empty()) << row.method << ": " << row.error;
    const keyscope::extract::KeyMethod* method = keyscope::extract::find_key_method(row.method);
    ASSERT_NE(method, nullptr);
    if (!method->honours_key_count) continue;
    EXPECT_EQ(row.keys, count) << row.method;
    EXPECT_GE(row.ratio_to_optimal, 1.0 - 1e-9) << row.method;
    if (row.method == "optimal") {
      saw_optimal = true;
      EXPECT_NEAR(row.ratio_to_optimal, 1.0, 1e-12);
    }
    if (row.method == "uniform") {
      EXPECT_NEAR(row.eq7, state.extraction().eq7, 1e-9);
      EXPECT_NEAR(row.position_mean_cm, state.extraction().position_mean_cm, 1e-9);
    }
  }
  EXPECT_TRUE(saw_optimal);
}

// A clip with marker glitches (01_03 has some on its fingers, thumbs and toes): the viewer holds
// the glitches `keyscope info` lists (the timeline marks them) and, like `keyscope extract`
// under --glitches auto, bridges them: the same keys.
TEST(ViewerLibrary, GlitchesAreTheOnesInfoListsAndBridgedAsExtractBridgesThem) {
  const std::string path = std::string(KEYSCOPE_CMU_DIR) + "/01_03.bvh";
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  ASSERT_TRUE(state.open(path)) << state.load_error();
  ASSERT_TRUE(state.extraction().error.empty()) << state.extraction().error;
  const keyscope::test::CliRun info = keyscope::test::run_keyscope("info " + path + " --json", false);
  ASSERT_EQ(info.code, 0);
  const nlohmann::json listed = nlohmann::json::parse(info.out)["glitches"];
  const std::vector<kx::Glitch>& glitches = state.clip()->glitches;
  ASSERT_FALSE(glitches.empty());
  ASSERT_EQ(glitches.size(), listed.size());
  for (std::size_t g = 0; g < glitches.size(); ++g) {
    EXPECT_EQ(glitches[g].first_frame, listed[g]["frame"].get<int>());
    EXPECT_EQ(glitches[g].frames, listed[g]["frames"].get<int>());
    EXPECT_EQ(state.clip()->motion.joints[static_cast<std::size_t>(glitches[g].joint)].name, listed[g]["joint"]);
  }
  const keyscope::test::CliRun extract = keyscope::test::run_keyscope("extract " + path + " --json -", false);
  ASSERT_EQ(extract.code, 0);
  EXPECT_EQ(state.extraction().keys, nlohmann::json::parse(extract.out)["keys"].get<std::vector<int>>());
  const keyscope::test::CliRun kept = keyscope::test::run_keyscope("extract " + path + " --glitches keep --json -", false);
  ASSERT_EQ(kept.code, 0);
  EXPECT_NE(state.extraction().keys, nlohmann::json::parse(kept.out)["keys"].get<std::vector<int>>())
      << "the glitches change the keys when they are not bridged, so the comparison above means something";
}

// The window and `keyscope render` read clips through clip_file_loader with the command's motion
// options: on a clip whose Spine and Head have position channels holding their OFFSET (0 10 0),
// replace keeps the OFFSET skeleton in the cached positions and in the reconstruction's FK, add
// moves each joint by its OFFSET once more. load_clip_file is the default (replace).
TEST(ViewerLibrary, ClipLoaderReadsThePositionChannelsAsTheOptionsSay) {
  const std::string six = std::string(KEYSCOPE_SOURCE_DIR) + "/tests/corpus/valid/six_channels_every_joint.bvh";
  keyscope::analysis::MotionReading add;
  add.position_channels = keyscope::motion::PositionChannels::Add;
  const kv::LoadResult replaced = kv::clip_file_loader(keyscope::analysis::MotionReading{})(six);
  const kv::LoadResult added = kv::clip_file_loader(add)(six);
  const kv::LoadResult by_default = kv::load_clip_file(six);
  ASSERT_TRUE(replaced.clip && added.clip && by_default.clip) << replaced.error << added.error;
  EXPECT_TRUE(by_default.clip->positions == replaced.clip->positions);
  // Frame 0, Spine (point 1): its own channels are (3, 3.5, 4), so its translation from Hips (in
  // Hips' rotated frame: the distance tells) is (3, 3.5, 4) replacing, (3, 13.5, 4) adding.
  const Eigen::Vector3d hips = replaced.clip->positions.block<1, 3>(0, 0).transpose();
  const Eigen::Vector3d spine_replaced = replaced.clip->positions.block<1, 3>(0, 3).transpose();
  const Eigen::Vector3d spine_added = added.clip->positions.block<1, 3>(0, 3).transpose();
  EXPECT_NEAR((spine_replaced - hips).norm(), Eigen::Vector3d(3, 3.5, 4).norm(), 1e-9);
  EXPECT_NEAR((spine_added - hips).norm(), Eigen::Vector3d(3, 13.5, 4).norm(), 1e-9);
  const kb::ChannelMatrix frames = added.clip->motion.channels;
  EXPECT_TRUE(keyscope::analysis::positions_of(*added.clip, frames) == added.clip->positions);
  EXPECT_FALSE(keyscope::analysis::positions_of(*replaced.clip, frames) == added.clip->positions);
}

// Key edits: a pin-only edit exports the bytes of `keyscope extract --pin`; keys added by hand
// are forced keys too ("pinned" lists them) and "added" says which.
TEST(ViewerLibrary, AnEditedKeySetExportsWhatExtractPinWrites) {
  const std::string path = keyscope::test::cmu("01_01.bvh");
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  ASSERT_TRUE(state.open(path));
  const auto keys = state.extraction().keys;
  ASSERT_GE(keys.size(), 10u);
  state.toggle_pin(keys[3]);
  state.toggle_pin(keys[8]);
  const std::string pins = std::to_string(keys[3]) + "," + std::to_string(keys[8]);
  EXPECT_EQ(without_time(state.export_json()), without_time(extract_json_text(path + " --pin " + pins)))
      << "a pin-only edit: the bytes differ";

  // The optimum with a key added by hand: `--method optimal --pin` with that frame.
  state.set_method("optimal");
  int frame = -1;
  for (std::size_t i = 0; i + 1 < state.extraction().keys.size() && frame < 0; ++i)
    if (state.extraction().keys[i + 1] - state.extraction().keys[i] > 20)
      frame = (state.extraction().keys[i] + state.extraction().keys[i + 1]) / 2;
  ASSERT_GE(frame, 0);
  state.playback().seek(frame);
  state.add_key_at_playhead();
  nlohmann::json exported = nlohmann::json::parse(state.export_json());
  EXPECT_EQ(exported["added"], nlohmann::json({frame}));
  EXPECT_FALSE(exported.contains("removed"));
  exported.erase("added");
  nlohmann::json written = extract_json(path + " --method optimal --pin " + pins + "," + std::to_string(frame));
  exported["time_ms"] = 0.0;
  written["time_ms"] = 0.0;
  EXPECT_EQ(exported, written);
  EXPECT_EQ(written["pin_mode"], "forced");

  // A removed key: out of the keys and listed; the figures are the edited set's.
  const int removed = state.extraction().keys[5];
  state.playback().seek(removed);
  state.remove_key_at_playhead();
  exported = nlohmann::json::parse(state.export_json());
  EXPECT_EQ(exported["removed"], nlohmann::json({removed}));
  EXPECT_EQ(exported["keys"], state.extraction().keys);
  EXPECT_EQ(exported["key_count"], state.extraction().keys.size());
  EXPECT_FALSE(std::binary_search(state.extraction().keys.begin(), state.extraction().keys.end(), removed));
}

// The window's runs go to the state's run thread on the clip's pool, and a change may cancel the
// one before: the result shown at the end is the one a run in the frame gives, bit for bit.
TEST(ViewerLibrary, ARunInTheBackgroundShowsWhatARunInTheFrameShows) {
  kv::RunScheduling background;
  background.wait_ms = 0.0;
  background.long_wait_ms = 0.0;
  kv::ViewerState in_frame(kv::load_clip_file, kv::library_extractor());
  kv::ViewerState behind(kv::load_clip_file, kv::library_extractor(), background);
  ASSERT_TRUE(in_frame.open(kClip0101));
  ASSERT_TRUE(behind.open(kClip0101));
  behind.finish_runs();
  EXPECT_EQ(without_time(behind.export_json()), without_time(in_frame.export_json()));
  const int joint = kv::first_turning_joint(in_frame.clip()->motion);
  ASSERT_GE(joint, 0);
  in_frame.set_joint_weight(joint, 0.25);
  behind.set_joint_weight(joint, 0.5);  // superseded at once, or shown and then replaced
  behind.set_joint_weight(joint, 0.25);
  behind.finish_runs();
  EXPECT_FALSE(behind.run_pending());
  EXPECT_EQ(behind.extraction().keys, in_frame.extraction().keys);
  EXPECT_EQ(without_time(behind.export_json()), without_time(in_frame.export_json()));
}

// A long clip's runs leave a core to the UI (core_sharing.hpp): its worker pool has every core
// but one (at least one), a short clip's every core.
TEST(ViewerLibrary, ALongClipsPoolLeavesACoreToTheUi) {
  EXPECT_EQ(kv::background_pool_threads(1), 1);
  EXPECT_EQ(kv::background_pool_threads(2), 1);
  EXPECT_EQ(kv::background_pool_threads(16), 15);
  const std::string& clip = kClip0101;  // 2752 frames
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const kv::LoadResult long_one = kv::clip_file_loader({}, 2000)(clip);
  const kv::LoadResult short_one = kv::clip_file_loader({}, 3000)(clip);
  const kv::LoadResult never = kv::clip_file_loader({}, 0)(clip);
  ASSERT_TRUE(long_one.clip && short_one.clip && never.clip);
  EXPECT_EQ(long_one.clip->workers->threads(), kv::background_pool_threads(cores));
  EXPECT_EQ(short_one.clip->workers->threads(), static_cast<int>(cores));
  EXPECT_EQ(never.clip->workers->threads(), static_cast<int>(cores));
}

// A clip's worker pool threads are named for what they are, long clip or short, so that top -H,
// gdb and perf tell them from the UI thread and the runs' thread.
TEST(ViewerLibrary, AClipsPoolThreadsAreNamed) {
#ifndef __linux__
  GTEST_SKIP() << "thread names are Linux's";
#else
  for (const int long_from : {2000, 3000}) {  // kClip0101 (2752 frames): long, then short
    const kv::LoadResult loaded = kv::clip_file_loader({}, long_from)(kClip0101);
    ASSERT_TRUE(loaded.clip);
    keyscope::base::WorkerPool& pool = *loaded.clip->workers;
    if (pool.threads() < 2) continue;  // the caller alone: no pool thread to name
    // Every chunk waits (up to 5 s) until a pool thread has taken one, so that one does.
    std::mutex mutex;
    std::condition_variable changed;
    std::set<std::string> names;
    const std::thread::id caller = std::this_thread::get_id();
    bool pool_thread_seen = false;
    pool.for_each(64, 1, [&](std::size_t, std::size_t) {
      std::unique_lock lock(mutex);
      if (std::this_thread::get_id() != caller) {
        char name[16] = {};
        pthread_getname_np(pthread_self(), name, sizeof name);
        names.insert(name);
        pool_thread_seen = true;
        changed.notify_all();
      }
      changed.wait_for(lock, std::chrono::seconds(5), [&] { return pool_thread_seen; });
    });
    EXPECT_EQ(names, std::set<std::string>{"keyscope-pool"}) << "long from " << long_from;
  }
#endif
}

// llvmpipe rasterizes on the drawing thread for a viewer that starts on a long clip, unless the
// user chose LP_NUM_THREADS (theirs is kept, whatever it says).
TEST(ViewerLibrary, TheDrawingThreadRasterizesOnlyForALongClipAndNeverOverTheUsersSetting) {
  EXPECT_TRUE(kv::wants_rasterizing_on_drawing_thread(100000, 5000, nullptr));
  EXPECT_TRUE(kv::wants_rasterizing_on_drawing_thread(5000, 5000, nullptr));
  EXPECT_FALSE(kv::wants_rasterizing_on_drawing_thread(4999, 5000, nullptr));
  EXPECT_FALSE(kv::wants_rasterizing_on_drawing_thread(100000, 5000, "4"));
  EXPECT_FALSE(kv::wants_rasterizing_on_drawing_thread(100000, 5000, ""));
  EXPECT_FALSE(kv::wants_rasterizing_on_drawing_thread(100000, 0, nullptr));  // no long clips
}

// threads_named counts this process's threads by name: the test's own, then two more named here.
TEST(ViewerLibrary, ThreadsAreCountedByName) {
#ifndef __linux__
  GTEST_SKIP() << "thread names are Linux's";
#else
  EXPECT_EQ(kv::threads_named("ks-counted-"), 0);
  std::mutex mutex;
  std::condition_variable changed;
  int named = 0;
  bool done = false;
  std::vector<std::thread> threads;
  for (const char* name : {"ks-counted-1", "ks-counted-2"})
    threads.emplace_back([&, name] {
      pthread_setname_np(pthread_self(), name);
      std::unique_lock lock(mutex);
      ++named;
      changed.notify_all();
      changed.wait(lock, [&] { return done; });
    });
  {
    std::unique_lock lock(mutex);
    changed.wait(lock, [&] { return named == 2; });
  }
  EXPECT_EQ(kv::threads_named("ks-counted-"), 2);
  EXPECT_EQ(kv::threads_named("ks-counted-2"), 1);
  EXPECT_GE(kv::threads_named(""), 3);  // every thread, this one among them
  {
    std::lock_guard lock(mutex);
    done = true;
  }
  changed.notify_all();
  for (std::thread& thread : threads) thread.join();
#endif
}
