// The analysis core (app/analysis) on real CMU clips: a clip is loaded once with its channels held
// once, a run that borrows from the previous one is bit for bit a fresh run, the request's T-pose
// and glitch handling complete the settings, and every refusal is a typed error that names the
// file (and line).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "analysis/errors.hpp"
#include "analysis/loaded_clip.hpp"
#include "analysis/run.hpp"
#include "analysis/run_json.hpp"
#include "keyscope/base/parallel.hpp"

namespace ka = keyscope::analysis;
namespace kb = keyscope::base;
namespace kx = keyscope::extract;
namespace fs = std::filesystem;

namespace {

const std::string kClip0101 = std::string(KEYSCOPE_CMU_DIR) + "/01_01.bvh";

std::shared_ptr<ka::LoadedClip> clip_0101() {
  static const std::shared_ptr<ka::LoadedClip> clip = ka::read_clip(kClip0101, {});
  return clip;
}

fs::path scratch(const std::string& name, const std::string& text) {
  const fs::path path = fs::path(KEYSCOPE_BINARY_DIR) / ("analysis_" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

bool same_bits(const Eigen::Ref<const kb::ChannelMatrix>& a, const Eigen::Ref<const kb::ChannelMatrix>& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) == 0;
}

void expect_same_run(const ka::Run& a, const ka::Run& b, const std::string& what) {
  EXPECT_EQ(a.keys, b.keys) << what;
  EXPECT_EQ(std::memcmp(&a.eq7.eq7, &b.eq7.eq7, sizeof(double)), 0) << what;
  EXPECT_EQ(std::memcmp(&a.position.mean, &b.position.mean, sizeof(double)), 0) << what;
  EXPECT_EQ(std::memcmp(&a.position.max, &b.position.max, sizeof(double)), 0) << what;
  EXPECT_EQ(a.position.per_frame_mean, b.position.per_frame_mean) << what;
  EXPECT_EQ(a.position.per_frame_max, b.position.per_frame_max) << what;
  EXPECT_EQ(a.position.per_joint_mean, b.position.per_joint_mean) << what;
  EXPECT_EQ(a.position.per_joint_max, b.position.per_joint_max) << what;
  EXPECT_EQ(std::memcmp(&a.eq7.sum_squared, &b.eq7.sum_squared, sizeof(double)), 0) << what;
  EXPECT_EQ(a.eq7.per_frame, b.eq7.per_frame) << what;
  EXPECT_EQ(a.eq7.columns, b.eq7.columns) << what;
  EXPECT_TRUE(same_bits(a.reconstruction, b.reconstruction)) << what;
}

// How many segments of `keys` (two neighbouring keys) are neighbours in `old_keys` too.
int segments_in_common(const kb::KeySet& keys, const kb::KeySet& old_keys) {
  int common = 0;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i)
    for (std::size_t j = 0; j + 1 < old_keys.size(); ++j)
      if (old_keys[j] == keys[i] && old_keys[j + 1] == keys[i + 1]) ++common;
  return common;
}

}  // namespace

TEST(AnalysisClip, HoldsTheChannelsOnceAndGivesThemBackWhole) {
  const ka::LoadedClip& clip = *clip_0101();
  EXPECT_TRUE(clip.skeleton.values.empty()) << "the channels live in motion.channels alone";
  EXPECT_EQ(clip.skeleton.frame_count, 0);
  ASSERT_GT(clip.frame_count(), 100);
  EXPECT_EQ(clip.positions.rows(), clip.frame_count());
  EXPECT_EQ(clip.positions.cols(), 3 * static_cast<int>(clip.skeleton.joints.size()));
  EXPECT_EQ(clip.point_count(), static_cast<int>(clip.skeleton.joints.size()));
  // The writer's clip: the skeleton with the channels back, the frames of the file's motion.
  const keyscope::motion::Clip whole = clip.clip_with_channels(clip.motion.channels);
  EXPECT_EQ(whole.frame_count, clip.frame_count());
  EXPECT_TRUE(same_bits(whole.motion(), clip.motion.channels));
  // And its positions are those of the clip (the same forward kinematics, another entry point).
  EXPECT_TRUE(same_bits(ka::positions_of(clip, clip.motion.channels), clip.positions));
  EXPECT_EQ(clip.leading_tpose_frames, 1) << "01_01 starts with the cgspeed conversion's T-pose";
  EXPECT_TRUE(clip.bounds_known);
  EXPECT_LT(clip.bounds_min.y(), clip.bounds_max.y());
}

// The viewer's weight change borrows the previous run's features and unchanged segments: the
// result must be that of a run from nothing, bit for bit, on one thread or on the clip's pool,
// linear or slerp.
TEST(AnalysisRun, ARunThatBorrowsFromThePreviousIsBitForBitAFreshOne) {
  auto clip = std::make_shared<ka::LoadedClip>(*clip_0101());
  clip->workers = std::make_shared<kb::WorkerPool>(3);
  for (const kx::Interpolation interpolation : {kx::Interpolation::Linear, kx::Interpolation::Slerp}) {
    for (const bool workers : {false, true}) {
      const ka::RunOptions options{.use_clip_workers = workers, .keep_reconstruction = true};
      ka::Request request;
      request.interpolation = interpolation;
      const ka::Run first = ka::run(*clip, request, nullptr, options);
      request.settings.weights = kx::WeightScheme::Custom;
      request.settings.custom_weights = {{"LeftUpLeg", 0.0}, {"RightArm", 0.2}, {"Spine", 3.0}};
      const ka::Run borrowed = ka::run(*clip, request, &first, options);
      const ka::Run fresh = ka::run(*clip, request, nullptr, {.keep_reconstruction = true});
      const std::string what = std::string(kx::to_string(interpolation)) + (workers ? ", pool" : ", one thread");
      ASSERT_NE(borrowed.keys, first.keys) << what << ": the weights must move keys for this to test anything";
      // And keep some segments: those are the ones whose reconstruction and errors are lent.
      ASSERT_GT(segments_in_common(borrowed.keys, first.keys), 0) << what;
      ASSERT_LT(segments_in_common(borrowed.keys, first.keys), static_cast<int>(borrowed.keys.size()) - 1) << what;
      EXPECT_EQ(borrowed.features, first.features) << what << ": only the weights moved, the features are lent";
      expect_same_run(borrowed, fresh, what);
      nlohmann::json a = ka::to_json(*clip, borrowed), b = ka::to_json(*clip, fresh);
      a.erase("time_ms");
      b.erase("time_ms");
      EXPECT_EQ(a.dump(), b.dump()) << what;
    }
  }
}

TEST(AnalysisRun, TheRequestsTPoseAndGlitchHandlingCompleteTheSettings) {
  ka::LoadedClip clip = *clip_0101();
  kx::Glitch glitch;
  glitch.first_frame = 40;
  glitch.frames = 2;
  glitch.joint = 3;
  clip.glitches = {glitch};
  ka::Request request;
  EXPECT_EQ(ka::settings_for(clip, request).skip_leading_frames, 1);
  EXPECT_EQ(ka::settings_for(clip, request).bridged_glitches.size(), 1u);
  request.tpose = kx::LeadingTPose::Keep;
  request.glitches = kx::GlitchHandling::Keep;
  EXPECT_EQ(ka::settings_for(clip, request).skip_leading_frames, 0);
  EXPECT_TRUE(ka::settings_for(clip, request).bridged_glitches.empty());
  request.tpose = kx::LeadingTPose::Skip;
  clip.leading_tpose_frames = 0;
  EXPECT_EQ(ka::settings_for(clip, request).skip_leading_frames, 1);
  kx::GlitchHandling handling{};
  EXPECT_TRUE(kx::parse("keep", handling));
  EXPECT_EQ(handling, kx::GlitchHandling::Keep);
  EXPECT_EQ(kx::to_string(kx::GlitchHandling::Auto), "auto");
  EXPECT_FALSE(kx::parse("bridge", handling));
}

TEST(AnalysisErrors, AFileThatDoesNotReadIsAnInputErrorNamingFileAndLine) {
  const fs::path bad = scratch("bad.bvh", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n}\n");
  try {
    ka::read_clip(bad.string(), {});
    FAIL() << "a broken file loaded";
  } catch (const ka::InputError& error) {
    const std::string message = error.what();
    // OFFSET has two numbers: the third is expected where "}" stands, on line 5.
    EXPECT_NE(message.find(bad.string() + ":5:1: expected a number"), std::string::npos) << message;
  }
  EXPECT_THROW(ka::read_clip((fs::path(KEYSCOPE_BINARY_DIR) / "no_such_clip.bvh").string(), {}), ka::InputError);
}

TEST(AnalysisErrors, AnUnknownMethodOrBadSettingsAreInputErrors) {
  const ka::LoadedClip& clip = *clip_0101();
  ka::Request request;
  request.method = "no-such-method";
  try {
    ka::run(clip, request);
    FAIL() << "an unknown method ran";
  } catch (const ka::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("known: isodata"), std::string::npos) << error.what();
  }
  request.method = "isodata";
  request.settings.pose_window_seconds = -1.0;
  EXPECT_THROW(ka::run(clip, request), ka::InputError);
}

TEST(AnalysisErrors, AWeightsFileNamesTheLineThatIsWrong) {
  const ka::LoadedClip& clip = *clip_0101();
  const fs::path good = scratch("good.weights", "# comment\nLeftUpLeg 0.5\n\nLeft Hand Index 1\n");
  EXPECT_THROW(ka::read_weights_file(good.string(), clip.skeleton), ka::InputError) << "no such joint";
  const fs::path bad = scratch("bad.weights", "LeftUpLeg 0.5\nSpine heavy\n");
  try {
    ka::read_weights_file(bad.string(), clip.skeleton);
    FAIL();
  } catch (const ka::InputError& error) {
    EXPECT_NE(std::string(error.what()).find(bad.string() + ":2: expected a weight"), std::string::npos) << error.what();
  }
  const fs::path fine = scratch("fine.weights", "LeftUpLeg 0.5  # a comment\nSpine 2\n");
  const auto weights = ka::read_weights_file(fine.string(), clip.skeleton);
  ASSERT_EQ(weights.size(), 2u);
  EXPECT_EQ(weights[0].first, "LeftUpLeg");
  EXPECT_EQ(weights[1].second, 2.0);
}
