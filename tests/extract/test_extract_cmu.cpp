// The paper's pipeline and the baselines on the real CMU clips (they fail, not skip, when the
// files are missing: the set-up is broken then).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cmu_motion.hpp"
#include "keyscope/extract/baselines.hpp"
#include "keyscope/extract/error.hpp"
#include "keyscope/extract/isodata.hpp"
#include "keyscope/extract/methods.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/motion/bvh_reader.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

kb::MotionData load(const std::string& name) { return keyscope::testing::load_cmu_motion(name); }

class CmuClip : public ::testing::TestWithParam<const char*> {};

TEST_P(CmuClip, IsodataIsDeterministicInRangeAndExactAtKeys) {
  const kb::MotionData motion = load(GetParam());
  ASSERT_GT(motion.frame_count(), 1000);
  ke::Settings settings;
  settings.skip_leading_frames = ke::leading_tpose_frames(motion);
  const ke::ExtractionResult first = ke::extract_isodata(motion, settings);
  const ke::ExtractionResult second = ke::extract_isodata(motion, settings);
  EXPECT_EQ(first.keys, second.keys);
  EXPECT_EQ(first.cluster, second.cluster);
  EXPECT_NO_THROW(ke::check_key_set(first.keys, motion.frame_count()));
  const int K = first.K;
  const auto count = static_cast<int>(first.keys.size());
  EXPECT_GE(count, K / 2 + 2);
  EXPECT_LE(count, 2 * K + 2 + settings.skip_leading_frames);
  // The threshold is interior on real data (Picture 1: T = 36 of 417), not the top value.
  EXPECT_GT(first.threshold.T, 1);
  EXPECT_LT(first.threshold.T, static_cast<int>(first.dif.size()));
  for (ke::Interpolation interpolation : {ke::Interpolation::Linear, ke::Interpolation::Slerp}) {
    const kb::ChannelMatrix reconstruction = ke::reconstruct(motion, first.keys, interpolation);
    const ke::ChannelError error = ke::rotation_channel_error(motion, reconstruction);
    EXPECT_TRUE(std::isfinite(error.eq7));
    EXPECT_GT(error.eq7, 0.0);
    EXPECT_LT(error.eq7, 6.0);
    for (int key : first.keys) EXPECT_EQ(error.per_frame[static_cast<std::size_t>(key)], 0.0) << key;
  }
}

// Features kept from one run to the next (the viewer's weight change) give the very result of a
// fresh run, for other weights too; features of other settings are not used.
TEST_P(CmuClip, KeptFeaturesGiveTheFreshResultAndOthersAreNotUsed) {
  const kb::MotionData motion = load(GetParam());
  ke::Settings settings;
  settings.skip_leading_frames = ke::leading_tpose_frames(motion);
  const std::shared_ptr<const ke::FrameFeatures> kept = ke::isodata_features(motion, settings);
  ASSERT_TRUE(kept->describes(motion, settings.angle_difference, settings.skip_leading_frames, settings.distance));
  const auto same = [](const ke::ExtractionResult& a, const ke::ExtractionResult& b) {
    EXPECT_EQ(a.keys, b.keys);
    EXPECT_EQ(a.cluster, b.cluster);
    EXPECT_EQ(a.dif, b.dif);  // bit for bit: the kept norms are weighed in the same order
    EXPECT_EQ(a.threshold.T, b.threshold.T);
    EXPECT_EQ(a.O_s, b.O_s);
  };
  same(ke::extract_isodata(motion, settings, kept), ke::extract_isodata(motion, settings));
  ke::Settings reweighted = settings;
  reweighted.weights = ke::WeightScheme::Equal;
  const ke::ExtractionResult equal = ke::extract_isodata(motion, reweighted, kept);
  same(equal, ke::extract_isodata(motion, reweighted));
  EXPECT_NE(equal.dif, ke::extract_isodata(motion, settings).dif);
  // Raw differences, or no T-pose skipped: the kept (wrapped, skipping) features do not describe
  // that run, so they are computed afresh.
  ke::Settings raw = settings;
  raw.angle_difference = ke::AngleDifference::Raw;
  EXPECT_FALSE(kept->describes(motion, raw.angle_difference, raw.skip_leading_frames, raw.distance));
  same(ke::extract_isodata(motion, raw, kept), ke::extract_isodata(motion, raw));
  // The rotation reading of Eq. 1: other features (quaternions), which do not depend on the
  // angle-difference setting.
  ke::Settings rotation = settings;
  rotation.distance = ke::FrameMetric::Rotation;
  EXPECT_FALSE(kept->describes(motion, rotation.angle_difference, rotation.skip_leading_frames, rotation.distance));
  same(ke::extract_isodata(motion, rotation, kept), ke::extract_isodata(motion, rotation));
  const std::shared_ptr<const ke::FrameFeatures> kept_rotation = ke::isodata_features(motion, rotation);
  ke::Settings rotation_raw = rotation;
  rotation_raw.angle_difference = ke::AngleDifference::Raw;
  EXPECT_TRUE(kept_rotation->describes(motion, rotation_raw.angle_difference, rotation_raw.skip_leading_frames,
                                       rotation_raw.distance));
  same(ke::extract_isodata(motion, rotation_raw, kept_rotation), ke::extract_isodata(motion, rotation));
  ke::Settings keep_tpose = settings;
  keep_tpose.skip_leading_frames = 0;
  same(ke::extract_isodata(motion, keep_tpose, kept), ke::extract_isodata(motion, keep_tpose));
}

TEST_P(CmuClip, BaselinesGiveExactlyTheAskedCount) {
  const kb::MotionData motion = load(GetParam());
  const int n = motion.frame_count();
  for (int count : {ke::paper_key_count(n, motion.frame_time, {}), n / 50, n / 12}) {
    for (const char* method : {"uniform", "saliency"}) {
      const kb::KeySet keys = ke::select_keys(method, motion, {}, count);
      EXPECT_EQ(static_cast<int>(keys.size()), count) << method;
      EXPECT_NO_THROW(ke::check_key_set(keys, n));
      const ke::ChannelError error = ke::rotation_channel_error(motion, ke::reconstruct(motion, keys));
      EXPECT_TRUE(std::isfinite(error.eq7)) << method;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Cmu, CmuClip, ::testing::Values("01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"));

}  // namespace
