// "Export keys" in every format it writes (app/viewer/key_export.hpp), on a real CMU clip with
// the real library: for a key set the CLI can name (pins), each file is byte for byte what
// `keyscope export` or `keyscope reduce` writes; for keys added and removed by hand, which no flag
// names, the file holds exactly the edited keys; a refused or failed export writes nothing.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cli_run.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "viewer/key_export.hpp"
#include "viewer/library_bridge.hpp"
#include "viewer/viewer_state.hpp"

namespace kv = keyscope::viewer;
namespace fs = std::filesystem;

namespace {

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A fresh folder of the test's own under the build tree.
fs::path scratch(const std::string& name) {
  const fs::path folder = fs::path(KEYSCOPE_BINARY_DIR) / "viewer_export" / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// The state on 01_01 with two of its found keys pinned; returns the pins as --pin's argument.
std::string open_with_two_pins(kv::ViewerState& state, const std::string& path) {
  EXPECT_TRUE(state.open(path)) << state.load_error();
  const auto keys = state.extraction().keys;
  EXPECT_GE(keys.size(), 10u);
  state.toggle_pin(keys[3]);
  state.toggle_pin(keys[8]);
  return std::to_string(keys[3]) + "," + std::to_string(keys[8]);
}

// Adds a key half way through the first long gap and removes another found key: an edited set
// no command-line flag can name. Returns {added, removed}.
std::pair<int, int> edit_by_hand(kv::ViewerState& state) {
  const auto keys = state.extraction().keys;
  int added = -1;
  for (std::size_t i = 0; i + 1 < keys.size() && added < 0; ++i)
    if (keys[i + 1] - keys[i] > 20) added = (keys[i] + keys[i + 1]) / 2;
  EXPECT_GE(added, 0);
  state.playback().seek(added);
  state.add_key_at_playhead();
  const int removed = state.extraction().keys[5] == added ? state.extraction().keys[6] : state.extraction().keys[5];
  state.playback().seek(removed);
  state.remove_key_at_playhead();
  return {added, removed};
}

}  // namespace

TEST(ViewerExport, TheExtensionPicksTheFormat) {
  EXPECT_EQ(kv::export_format("keys.json"), kv::ExportFormat::Json);
  EXPECT_EQ(kv::export_format("keys"), kv::ExportFormat::Json);
  EXPECT_EQ(kv::export_format("clip.gltf"), kv::ExportFormat::Gltf);
  EXPECT_EQ(kv::export_format("CLIP.GLB"), kv::ExportFormat::Gltf);
  EXPECT_EQ(kv::export_format("dir.bvh/reduced.Bvh"), kv::ExportFormat::Bvh);
  EXPECT_EQ(kv::export_format("clip.bvh.json"), kv::ExportFormat::Json);
}

// Pinned keys are what `--pin` names, so the viewer's glTF is the bytes `keyscope export` writes,
// under both samplers.
TEST(ViewerExport, GltfOfPinnedKeysIsWhatKeyscopeExportWrites) {
  const std::string path = keyscope::test::cmu("01_01.bvh");
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  const std::string pins = open_with_two_pins(state, path);
  const fs::path folder = scratch("gltf_pins");
  for (const auto& [interpolation, word] : {std::pair{keyscope::extract::Interpolation::Slerp, "slerp"},
                                            std::pair{keyscope::extract::Interpolation::Cubic, "cubic"}}) {
    state.set_interpolation(interpolation);
    for (const char* extension : {".glb", ".gltf"}) {
      const fs::path mine = folder / (std::string("viewer_") + word + extension);
      const fs::path theirs = folder / (std::string("cli_") + word + extension);
      const std::string message = kv::export_keys(state, mine.string(), false);
      EXPECT_NE(message.find(std::to_string(state.extraction().keys.size()) + " key-frames"), std::string::npos)
          << message;
      const auto cli = keyscope::test::run_keyscope(
          "export " + path + " --pin " + pins + " --interp " + word + " --out " + theirs.string(), true);
      ASSERT_EQ(cli.code, 0) << cli.out;
      EXPECT_EQ(read_bytes(mine), read_bytes(theirs)) << word << extension << ": the bytes differ";
    }
  }
}

// Keys added and removed by hand: the animation's key times are the edited set's, in seconds.
TEST(ViewerExport, GltfOfAnEditedSetHasTheEditedKeysAsKeys) {
  const std::string path = keyscope::test::cmu("01_01.bvh");
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  open_with_two_pins(state, path);
  state.set_interpolation(keyscope::extract::Interpolation::Cubic);
  const auto [added, removed] = edit_by_hand(state);
  const auto keys = state.extraction().keys;
  ASSERT_TRUE(std::binary_search(keys.begin(), keys.end(), added));
  ASSERT_FALSE(std::binary_search(keys.begin(), keys.end(), removed));
  const fs::path file = scratch("gltf_edits") / "edited.glb";
  kv::export_keys(state, file.string(), false);

  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, file.string())) << error;
  ASSERT_EQ(model.animations.size(), 1u);
  const double frame_time = state.clip()->skeleton.frame_time;
  int cubic_samplers = 0;
  for (const tinygltf::AnimationSampler& sampler : model.animations[0].samplers) {
    if (sampler.interpolation != "CUBICSPLINE") continue;  // a joint sampled at every frame
    ++cubic_samplers;
    const tinygltf::Accessor& times = model.accessors[static_cast<size_t>(sampler.input)];
    ASSERT_EQ(times.count, keys.size());
    const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(times.bufferView)];
    const auto* seconds = reinterpret_cast<const float*>(model.buffers[static_cast<size_t>(view.buffer)].data.data() +
                                                         view.byteOffset + times.byteOffset);
    for (size_t k = 0; k < keys.size(); ++k)
      EXPECT_NEAR(seconds[k], keys[k] * frame_time, 1e-6) << "key " << k;
  }
  EXPECT_GT(cubic_samplers, 0);
}

// Euler-linear has no glTF sampler: the export says which interpolations work and writes nothing.
TEST(ViewerExport, GltfRefusesEulerLinearAndWritesNothing) {
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  ASSERT_TRUE(state.open(keyscope::test::cmu("01_01.bvh")));
  state.set_interpolation(keyscope::extract::Interpolation::Linear);
  const fs::path file = scratch("gltf_linear") / "linear.gltf";
  try {
    kv::export_keys(state, file.string(), false);
    ADD_FAILURE() << "linear was exported";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("slerp or cubic"), std::string::npos) << error.what();
  }
  EXPECT_FALSE(fs::exists(file));
}

// A BVH of pinned keys is what `keyscope reduce --pin` writes, key-frames only and resampled.
TEST(ViewerExport, BvhOfPinnedKeysIsWhatKeyscopeReduceWrites) {
  const std::string path = keyscope::test::cmu("01_01.bvh");
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  const std::string pins = open_with_two_pins(state, path);
  state.set_interpolation(keyscope::extract::Interpolation::Slerp);
  const fs::path folder = scratch("bvh_pins");
  for (const bool resample : {false, true}) {
    const std::string tag = resample ? "resampled" : "keys";
    const fs::path mine = folder / ("viewer_" + tag + ".bvh");
    const fs::path theirs = folder / ("cli_" + tag + ".bvh");
    kv::export_keys(state, mine.string(), resample);
    const auto cli = keyscope::test::run_keyscope("reduce " + path + " --pin " + pins + " --interp slerp --out " +
                                                      theirs.string() + (resample ? " --resample" : ""),
                                                  true);
    ASSERT_EQ(cli.code, 0) << cli.out;
    EXPECT_EQ(read_bytes(mine), read_bytes(theirs)) << tag << ": the bytes differ";
    const auto beside = nlohmann::json::parse(read_bytes(folder / ("viewer_" + tag + ".keys.json")));
    const auto cli_beside = nlohmann::json::parse(read_bytes(folder / ("cli_" + tag + ".keys.json")));
    EXPECT_EQ(beside["keys"], cli_beside["keys"]);
    EXPECT_EQ(beside["pinned"], cli_beside["pinned"]);
    EXPECT_EQ(beside["content"], cli_beside["content"]);
    EXPECT_EQ(beside["bvh"], mine.string());
  }
}

// Keys added and removed by hand: BVH frame k is source frame keys[k], and the JSON beside it
// names the keys and the edits.
TEST(ViewerExport, BvhOfAnEditedSetHoldsTheEditedKeyFrames) {
  const std::string path = keyscope::test::cmu("01_01.bvh");
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  open_with_two_pins(state, path);
  const auto [added, removed] = edit_by_hand(state);
  const auto keys = state.extraction().keys;
  const fs::path file = scratch("bvh_edits") / "edited.bvh";
  const std::string message = kv::export_keys(state, file.string(), false);
  EXPECT_NE(message.find("edited.keys.json"), std::string::npos) << message;

  const auto written = keyscope::motion::read_bvh_file(file);
  ASSERT_TRUE(written.ok());
  // The writer's numbers round-trip (shortest form), so the rows are the source's exactly.
  const auto& source = state.clip()->motion.channels;
  ASSERT_EQ(written.clip->frame_count, static_cast<int>(keys.size()));
  for (size_t k = 0; k < keys.size(); ++k)
    for (Eigen::Index c = 0; c < source.cols(); ++c)
      ASSERT_EQ(written.clip->value(static_cast<int>(k), static_cast<int>(c)), source(keys[k], c))
          << "BVH frame " << k << " (source frame " << keys[k] << "), channel " << c;
  const auto beside = nlohmann::json::parse(read_bytes(file.parent_path() / "edited.keys.json"));
  EXPECT_EQ(beside["keys"], keys);
  EXPECT_EQ(beside["added"], nlohmann::json({added}));
  EXPECT_EQ(beside["removed"], nlohmann::json({removed}));
  EXPECT_EQ(beside["content"], "key-frames only: BVH frame k is source frame keys[k]");
}

// A file that cannot be written: a message naming it, and no file left behind.
TEST(ViewerExport, AnUnwritablePathThrowsAndLeavesNoFile) {
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  ASSERT_TRUE(state.open(keyscope::test::cmu("01_01.bvh")));
  state.set_interpolation(keyscope::extract::Interpolation::Slerp);
  const fs::path folder = scratch("unwritable") / "no_such_folder";
  for (const char* name : {"keys.json", "clip.glb", "clip.bvh"}) {
    EXPECT_THROW(kv::export_keys(state, (folder / name).string(), false), std::runtime_error) << name;
    EXPECT_FALSE(fs::exists(folder)) << name;
  }
}

// Without a clip there is nothing to export.
TEST(ViewerExport, NoClipNoExport) {
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  EXPECT_THROW(kv::export_keys(state, (scratch("none") / "keys.json").string(), false), std::runtime_error);
}
