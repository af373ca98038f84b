#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "keyscope/extract/error.hpp"
#include "keyscope/extract/isodata.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/extract/tpose.hpp"
#include "synthetic.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

// Properties every extraction result must have.
void expect_well_formed(const kb::MotionData& motion, const ke::ExtractionResult& result) {
  const int n = motion.frame_count();
  ASSERT_EQ(result.frame_count, n);
  ASSERT_EQ(static_cast<int>(result.cluster.size()), n);
  EXPECT_NO_THROW(ke::check_key_set(result.keys, n));
  if (n > 0) {
    EXPECT_EQ(result.keys.front(), 0);
    EXPECT_EQ(result.keys.back(), n - 1);
  }
  for (double d : result.dif) EXPECT_TRUE(std::isfinite(d));
  for (double d : result.threshold.curve) EXPECT_TRUE(std::isfinite(d));
  EXPECT_TRUE(std::isfinite(result.threshold.D_T));
  EXPECT_TRUE(result.centres.allFinite());
  for (const ke::ClusterSummary& c : result.clusters) {
    EXPECT_TRUE(std::isfinite(c.dispersion));
    EXPECT_EQ(result.cluster[static_cast<std::size_t>(c.key_frame)],
              &c - result.clusters.data());
  }
  if (n > 0) {
    for (ke::Interpolation interpolation : {ke::Interpolation::Linear, ke::Interpolation::Slerp}) {
      const kb::ChannelMatrix out = ke::reconstruct(motion, result.keys, interpolation);
      EXPECT_TRUE(out.allFinite());
      for (int key : result.keys) EXPECT_EQ(out.row(key), motion.channels.row(key));
    }
  }
}

}  // namespace

TEST(Isodata, TPoseFrameIsSkippedAndKept) {
  ke::synthetic::PoseClip clip = ke::synthetic::pose_clip(4, 50, 20);
  clip.motion.channels.row(0).setZero();
  clip.motion.channels(0, 3) = 90.0;  // whole degrees, mostly 0, far from frame 1
  ke::Settings settings;
  ASSERT_EQ(ke::leading_tpose_frames(clip.motion), 1);
  EXPECT_EQ(ke::leading_tpose_frames(ke::synthetic::pose_clip(4, 50, 20).motion), 0);
  settings.skip_leading_frames = 1;
  const ke::ExtractionResult result = ke::extract_isodata(clip.motion, settings);
  expect_well_formed(clip.motion, result);
  EXPECT_EQ(result.keys[0], 0);
  EXPECT_EQ(result.keys[1], 1);
  EXPECT_EQ(result.cluster[0], -1);
  EXPECT_EQ(result.initial_class[0], -1);
  EXPECT_EQ(result.dif.size(), static_cast<std::size_t>(clip.motion.frame_count() - 1));
  EXPECT_NE(result.threshold.pair_frame, 0);  // the T-pose step is not the threshold
}

TEST(Isodata, KScalesWithTheFrameRateAsAnOption) {
  ke::Settings settings;
  EXPECT_EQ(ke::expected_cluster_count(2752, 1.0 / 120.0, settings), 110);
  EXPECT_EQ(ke::expected_cluster_count(3000, 1.0 / 100.0, settings), 144);  // 3000 * 1.2 / 25
  settings.rate_scaling = ke::RateScaling::PerFrame;
  EXPECT_EQ(ke::expected_cluster_count(3000, 1.0 / 100.0, settings), 120);
  EXPECT_EQ(ke::expected_cluster_count(3, 1.0 / 120.0, settings), 1);
  EXPECT_EQ(ke::paper_key_count(418, 1.0 / 120.0, settings), 18);
}

TEST(Isodata, DistinctPosesEachGetAKeyInBothClusterSpaces) {
  const ke::synthetic::PoseClip clip = ke::synthetic::pose_clip(5, 60, 15);
  for (ke::ClusterSpace space : {ke::ClusterSpace::Runs, ke::ClusterSpace::Pose}) {
    ke::Settings settings;
    settings.cluster_space = space;
    const ke::ExtractionResult result = ke::extract_isodata(clip.motion, settings);
    expect_well_formed(clip.motion, result);
    const int K = result.K;
    EXPECT_EQ(K, clip.motion.frame_count() / 25);
    EXPECT_GE(static_cast<int>(result.keys.size()), K / 2 + 2);
    EXPECT_LE(static_cast<int>(result.keys.size()), 2 * K + 2);
    for (const auto& [first, last] : clip.holds) {
      const bool keyed = std::any_of(result.keys.begin(), result.keys.end(),
                                     [&](int k) { return k >= first && k <= last; });
      EXPECT_TRUE(keyed) << "no key in the hold " << first << ".." << last << " (" << ke::to_string(space) << ")";
    }
  }
}

TEST(Isodata, ConstantClipGivesTheTwoEndFrames) {
  kb::MotionData motion = ke::synthetic::chain_skeleton(3, 100);
  motion.channels.setConstant(12.5);
  const ke::ExtractionResult result = ke::extract_isodata(motion, {});
  expect_well_formed(motion, result);
  EXPECT_EQ(result.keys, (kb::KeySet{0, 99}));
  EXPECT_DOUBLE_EQ(result.threshold.D_T, 0.0);
  EXPECT_EQ(result.initial_class_count, 1);
  EXPECT_EQ(result.clusters.size(), 1u);
  const ke::ChannelError error = ke::rotation_channel_error(motion, ke::reconstruct(motion, result.keys));
  EXPECT_EQ(error.eq7, -std::numeric_limits<double>::infinity());
}

TEST(Isodata, ShortClips) {
  for (int frames : {0, 1, 2, 3, 24}) {
    kb::MotionData motion = ke::synthetic::chain_skeleton(3, frames);
    for (int f = 0; f < frames; ++f)
      for (int k = 0; k < motion.channel_count(); ++k) motion.channels(f, k) = 10.0 * std::sin(0.4 * f + k);
    const ke::ExtractionResult result = ke::extract_isodata(motion, {});
    expect_well_formed(motion, result);
    switch (frames) {
      case 0: EXPECT_TRUE(result.keys.empty()); break;
      case 1: EXPECT_EQ(result.keys, (kb::KeySet{0})); break;
      case 2: EXPECT_EQ(result.keys, (kb::KeySet{0, 1})); break;
      default:
        // K = 1 (Eq. 3 floored, at least one cluster): the frame nearest its centre and the ends.
        EXPECT_EQ(result.K, 1);
        EXPECT_LE(result.keys.size(), 3u);
        EXPECT_GE(result.keys.size(), 2u);
    }
  }
}

TEST(Isodata, DuplicatedFramesKeepEveryPoseKeyed) {
  const ke::synthetic::PoseClip clip = ke::synthetic::pose_clip(5, 60, 15);
  kb::MotionData doubled = clip.motion;
  doubled.channels.resize(2 * clip.motion.frame_count(), clip.motion.channel_count());
  for (int f = 0; f < clip.motion.frame_count(); ++f)
    doubled.channels.row(2 * f) = doubled.channels.row(2 * f + 1) = clip.motion.channels.row(f);
  const ke::ExtractionResult result = ke::extract_isodata(doubled, {});
  expect_well_formed(doubled, result);
  for (std::size_t i = 0; i < result.dif.size(); i += 2) EXPECT_EQ(result.dif[i], 0.0);
  for (const auto& [first, last] : clip.holds) {
    const bool keyed = std::any_of(result.keys.begin(), result.keys.end(),
                                   [&](int k) { return k >= 2 * first && k <= 2 * last + 1; });
    EXPECT_TRUE(keyed) << first;
  }
  EXPECT_GE(static_cast<int>(result.keys.size()), result.K / 2 + 2);
  EXPECT_LE(static_cast<int>(result.keys.size()), 2 * result.K + 2);
}

TEST(Isodata, SplitIsTriggeredByAWideClassBelowKOverTwo) {
  // One jump in the light leaf joint sets D_T; a slow ramp of the (nearly weightless) root then
  // stays one initial class although it spreads far more than O_s = the unweighted jump.
  kb::MotionData motion = ke::synthetic::chain_skeleton(2, 200);
  motion.channels(0, 6) = -10.0;  // joint 1, Z: the jump between frames 0 and 1
  for (int f = 1; f < 200; ++f) motion.channels(f, 3) = 1.0 * f;  // root Z ramp, 1 degree a frame
  ke::Settings settings;
  settings.weights = ke::WeightScheme::Custom;
  settings.custom_weights = {{"joint0", 0.001}, {"joint1", 1.0}};
  const ke::ExtractionResult result = ke::extract_isodata(motion, settings);
  expect_well_formed(motion, result);
  EXPECT_EQ(result.threshold.pair_frame, 0);
  EXPECT_EQ(result.initial_class_count, 2);
  ASSERT_FALSE(result.iterations.empty());
  EXPECT_EQ(result.iterations.front().phase, ke::Phase::Split);
  EXPECT_GT(result.iterations.front().splits, 0);
  EXPECT_GT(result.iterations.front().count_after, 2);
}

TEST(Isodata, MergeIsTriggeredByManySmallClassesAbove2K) {
  // Two poses alternating every 5 frames: 20 initial classes of 5 frames, K = 4 > 20 / 2K.
  kb::MotionData motion = ke::synthetic::chain_skeleton(2, 100);
  for (int f = 0; f < 100; ++f)
    for (int k = 3; k < motion.channel_count(); ++k) motion.channels(f, k) = ((f / 5) % 2) ? 30.0 : 0.0;
  const ke::ExtractionResult result = ke::extract_isodata(motion, {});
  expect_well_formed(motion, result);
  EXPECT_EQ(result.initial_class_count, 20);
  EXPECT_EQ(result.K, 4);
  ASSERT_FALSE(result.iterations.empty());
  EXPECT_EQ(result.iterations.front().phase, ke::Phase::Merge);
  EXPECT_GT(result.iterations.front().merges, 0);
  EXPECT_LE(static_cast<int>(result.clusters.size()), 2 * result.K);
}

TEST(Isodata, AdjacentCutGivesTPlusOneInitialClasses) {
  const ke::synthetic::PoseClip clip = ke::synthetic::pose_clip(4, 30, 12);
  ke::Settings settings;
  settings.initial_classes = ke::InitialClasses::AdjacentCut;
  const ke::ExtractionResult result = ke::extract_isodata(clip.motion, settings);
  expect_well_formed(clip.motion, result);
  // Picture 1: "35 elements greater than D_36, so the number of initial classes is 37" (no ties).
  int at_least = 0;
  for (double d : result.dif) at_least += d >= result.threshold.D_T ? 1 : 0;
  EXPECT_EQ(result.initial_class_count, at_least + 1);
}

TEST(Isodata, SameInputSameResultAndEveryOptionWorks) {
  const kb::MotionData motion = ke::synthetic::wavy_clip(1500, 6);
  std::vector<ke::Settings> variants(10);
  variants[1].dispersion = ke::Dispersion::Printed;
  variants[2].initial_classes = ke::InitialClasses::AdjacentCut;
  variants[3].cluster_space = ke::ClusterSpace::Pose;
  variants[4].threshold_update = ke::ThresholdUpdate::Static;
  variants[5].angle_difference = ke::AngleDifference::Raw;
  variants[6].weights = ke::WeightScheme::Equal;
  variants[7].max_merges_per_iteration = 2;
  variants[8].distance = ke::FrameMetric::Rotation;
  variants[9].distance = ke::FrameMetric::Rotation;
  variants[9].cluster_space = ke::ClusterSpace::Pose;
  for (const ke::Settings& settings : variants) {
    const ke::ExtractionResult a = ke::extract_isodata(motion, settings);
    const ke::ExtractionResult b = ke::extract_isodata(motion, settings);
    expect_well_formed(motion, a);
    EXPECT_EQ(a.keys, b.keys);
    EXPECT_EQ(a.cluster, b.cluster);
    EXPECT_GE(static_cast<int>(a.keys.size()), a.K / 2 + 2);
    EXPECT_LE(static_cast<int>(a.keys.size()), 2 * a.K + 2);
  }
}

TEST(Isodata, NonFiniteAndHugeValuesGiveADefinedResult) {
  kb::MotionData motion = ke::synthetic::wavy_clip(120, 3);
  motion.channels(5, 4) = std::numeric_limits<double>::quiet_NaN();
  motion.channels(9, 5) = std::numeric_limits<double>::infinity();
  motion.channels(20, 6) = 1e300;
  motion.channels(21, 6) = -1e300;
  for (ke::AngleDifference difference : {ke::AngleDifference::Wrapped, ke::AngleDifference::Raw})
  for (ke::FrameMetric metric : {ke::FrameMetric::Euler, ke::FrameMetric::Rotation}) {
    ke::Settings settings;
    settings.angle_difference = difference;
    settings.distance = metric;
    const ke::ExtractionResult result = ke::extract_isodata(motion, settings);
    for (double d : result.dif) EXPECT_TRUE(std::isfinite(d));
    EXPECT_TRUE(result.centres.allFinite());
    EXPECT_NO_THROW(ke::check_key_set(result.keys, motion.frame_count()));
    EXPECT_EQ(result.keys.front(), 0);
    EXPECT_EQ(result.keys.back(), 119);
  }
}
