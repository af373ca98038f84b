// The viewer's state on the real reader and extraction library, on real CMU clips: the key set
// the viewer shows is the one the library gives for the same settings, a weight change changes
// it as the library says, and a file that does not read leaves the current clip in place.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "keyscope/extract/isodata.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/clip.hpp"
#include "viewer/library_bridge.hpp"
#include "viewer/viewer_state.hpp"

namespace kv = keyscope::viewer;
namespace kx = keyscope::extract;

namespace {

const std::string kClip0101 = std::string(KEYSCOPE_CMU_DIR) + "/01_01.bvh";
const std::string kBoxing = std::string(KEYSCOPE_CMU_DIR) + "/Boxing_Toes.bvh";

kx::MotionData library_input(const std::string& path) {
  auto read = keyscope::motion::read_bvh_file(path);
  EXPECT_TRUE(read.ok());
  return keyscope::motion::to_motion_data(*read.clip);
}

kx::Settings custom_settings(const kx::MotionData& motion, const std::vector<double>& weights) {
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
  const kv::ViewerClip& clip = *state.clip();
  EXPECT_EQ(clip.frame_count(), 2752);
  EXPECT_EQ(clip.positions.rows(), 2752);
  EXPECT_EQ(clip.positions.cols(), 3 * clip.point_count());
  ASSERT_TRUE(state.extraction().error.empty()) << state.extraction().error;

  // The default preset is the library's hierarchy weighting (Eq. 1, paper-notes.md section 1).
  // Like `keyscope extract`'s default (--tpose auto), the T-pose frame 0 stays out of the
  // clustering, so the threshold is not the degenerate T = 1 its step to frame 1 would give.
  const kx::MotionData motion = library_input(kClip0101);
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
  const kx::KeySet before = state.extraction().keys;

  // Weigh only the root: the keys follow the root's rotation alone. Each change runs at once.
  const int joints = static_cast<int>(state.clip()->motion.joints.size());
  const int runs_before = state.extraction_count();
  for (int j = 1; j + 1 < joints; ++j) state.set_joint_weight(j, 0.0);
  const kx::KeySet second_last = state.extraction().keys;
  state.set_joint_weight(joints - 1, 0.0);
  EXPECT_EQ(state.extraction_count(), runs_before + joints - 1);
  const std::vector<double> weights = state.request().joint_weights;
  EXPECT_DOUBLE_EQ(weights[0], 1.0);

  const kx::MotionData motion = library_input(kClip0101);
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
  const kx::KeySet keys = state.extraction().keys;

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
  state.set_interpolation(kv::Interpolation::Slerp);
  state.set_joint_weight(7, 0.0);
  const kv::ViewerClip& clip = *state.clip();
  for (auto interpolation : {kx::Interpolation::Slerp}) {
    const kx::ChannelMatrix rebuilt = kx::reconstruct(clip.motion, state.extraction().keys, interpolation);
    const kv::PositionMatrix fresh = clip.forward_kinematics(rebuilt);
    ASSERT_EQ(fresh.rows(), state.extraction().reconstruction.rows());
    EXPECT_LT((fresh - state.extraction().reconstruction).cwiseAbs().maxCoeff(), 1e-9);
  }
}
