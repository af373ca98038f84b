#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "keyscope/extract/distance.hpp"
#include "keyscope/extract/error.hpp"
#include "keyscope/extract/isodata.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/extract/threshold.hpp"
#include "keyscope/extract/tpose.hpp"
#include "synthetic.hpp"

namespace ke = keyscope::extract;

namespace {

// Properties every extraction result must have.
void expect_well_formed(const ke::MotionData& motion, const ke::ExtractionResult& result) {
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
      const ke::ChannelMatrix out = ke::reconstruct(motion, result.keys, interpolation);
      EXPECT_TRUE(out.allFinite());
      for (int key : result.keys) EXPECT_EQ(out.row(key), motion.channels.row(key));
    }
  }
}

double brute_dispersion(std::vector<double> values, int T, ke::Dispersion dispersion) {
  std::sort(values.begin(), values.end(), std::greater<>());
  auto delta = [&](int begin, int end) {
    double mean = 0.0;
    for (int i = begin; i < end; ++i) mean += values[static_cast<std::size_t>(i)];
    mean /= (end - begin);
    double ssd = 0.0;
    for (int i = begin; i < end; ++i)
      ssd += (values[static_cast<std::size_t>(i)] - mean) * (values[static_cast<std::size_t>(i)] - mean);
    if (dispersion == ke::Dispersion::Within) return ssd;
    return dispersion == ke::Dispersion::Variance ? ssd / (end - begin) : std::sqrt(ssd) / (end - begin);
  };
  return delta(0, T) + delta(T, static_cast<int>(values.size()));
}

}  // namespace

TEST(Weights, HierarchyWeighsParentsMoreEqualIsFlatCustomByName) {
  const ke::MotionData motion = ke::synthetic::chain_skeleton(3, 2);
  const std::vector<double> h = ke::hierarchy_weights(motion);
  EXPECT_DOUBLE_EQ(h[0], 3.0 / 6.0);
  EXPECT_DOUBLE_EQ(h[1], 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(h[2], 1.0 / 6.0);
  const std::vector<double> e = ke::equal_weights(motion);
  EXPECT_DOUBLE_EQ(e[0], 1.0 / 3.0);
  ke::Settings settings;
  settings.weights = ke::WeightScheme::Custom;
  settings.custom_weights = {{"joint2", 2.0}, {"joint0", 0.0}};
  const std::vector<double> c = ke::joint_weights(motion, settings);
  EXPECT_DOUBLE_EQ(c[0], 0.0);
  EXPECT_DOUBLE_EQ(c[1], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(c[2], 2.0 / 3.0);
  settings.custom_weights = {{"nose", 1.0}};
  EXPECT_THROW(ke::joint_weights(motion, settings), std::invalid_argument);
}

TEST(Distance, Eq1IsWeightedSumOfJointNormsWithWrapOrRaw) {
  ke::MotionData motion = ke::synthetic::chain_skeleton(2, 2);
  motion.channels.row(1) << 0, 0, 0, 3, 4, 0, 179, 0, 0;
  motion.channels(0, 6) = -179;
  const std::vector<double> w{0.25, 0.75};
  const ke::FrameDistance wrapped(motion, w, ke::AngleDifference::Wrapped);
  EXPECT_DOUBLE_EQ(wrapped(wrapped.row(0), wrapped.row(1)), 0.25 * 5.0 + 0.75 * 2.0);
  EXPECT_DOUBLE_EQ(wrapped.unweighted(wrapped.row(0), wrapped.row(1)), 7.0);
  const ke::FrameDistance raw(motion, w, ke::AngleDifference::Raw);
  EXPECT_DOUBLE_EQ(raw(raw.row(0), raw.row(1)), 0.25 * 5.0 + 0.75 * 358.0);
  EXPECT_DOUBLE_EQ(ke::wrap_degrees(540.0), 180.0);
  EXPECT_DOUBLE_EQ(ke::wrap_degrees(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(ke::wrap_degrees(-181.0), 179.0);
}

// Eq. 1, rotation reading, on hand-made frames: one joint turning about one axis, the other
// about another, so each joint's relative rotation angle is known exactly.
TEST(Distance, RotationReadingWeighsEachJointsRelativeRotationAngle) {
  ke::MotionData motion = ke::synthetic::chain_skeleton(2, 3);
  motion.channels.row(0) << 0, 0, 0, 10, 0, 0, 179, 0, 0;
  motion.channels.row(1) << 0, 0, 0, 13, 0, 0, -179, 0, 0;
  motion.channels.row(2) << 0, 0, 0, 13, 0, 0, -179 + 360.0 * 3, 0, 0;  // whole turns: no motion
  const std::vector<double> w{0.25, 0.75};
  const ke::FrameDistance rotation(motion, w, ke::AngleDifference::Raw, ke::FrameMetric::Rotation);
  ASSERT_EQ(rotation.dimension(), 8);  // a quaternion per joint
  EXPECT_NEAR(rotation(rotation.row(0), rotation.row(1)), 0.25 * 3.0 + 0.75 * 2.0, 1e-12);
  EXPECT_NEAR(rotation.unweighted(rotation.row(0), rotation.row(1)), 5.0, 1e-12);
  EXPECT_NEAR(rotation(rotation.row(1), rotation.row(2)), 0.0, 1e-12);
  EXPECT_EQ(rotation.difference(5.0, -5.0), 10.0);  // plain differences of the components
  const std::vector<double> dif = rotation.adjacent_differences();
  ASSERT_EQ(dif.size(), 2u);
  EXPECT_NEAR(dif[0], 1.5 + 0.75, 1e-12);
  // Sign-continuous features: the two frames of the 179/-179 crossing are near in feature space
  // (their 4-vectors, scaled by 360/pi, differ by about the turn in degrees).
  double squared = 0.0;
  for (int k = 0; k < 8; ++k) squared += std::pow(rotation.row(1)[k] - rotation.row(0)[k], 2);
  EXPECT_NEAR(std::sqrt(squared), std::hypot(3.0, 2.0), 0.01);
}

TEST(Threshold, Eq2OnAHandMadeDifFindsTheKnownT) {
  // Three large steps among small ones: the split after the third largest value is the minimum.
  const std::vector<double> dif{1.0, 10.0, 1.2, 0.8, 10.5, 1.1, 0.9, 9.5, 1.0, 1.05};
  for (ke::Dispersion dispersion : {ke::Dispersion::Within, ke::Dispersion::Variance, ke::Dispersion::Printed}) {
    const ke::Threshold t = ke::adaptive_threshold(dif, dispersion);
    EXPECT_EQ(t.T, 3);
    EXPECT_DOUBLE_EQ(t.D_T, 9.5);
    EXPECT_EQ(t.pair_frame, 7);
    ASSERT_EQ(t.curve.size(), dif.size() - 1);
    for (int T = 1; T < static_cast<int>(dif.size()); ++T)
      EXPECT_NEAR(t.curve[static_cast<std::size_t>(T - 1)], brute_dispersion(dif, T, dispersion), 1e-9);
    EXPECT_EQ(t.order.front(), 4);
  }
}

TEST(Threshold, TheTwoReadingsDifferWhereClassSizesDiffer) {
  // A long tail of moderate values: the printed reading (dispersion / size) prefers a larger
  // class 1 than the variance reading.
  std::vector<double> dif;
  for (int i = 0; i < 200; ++i) dif.push_back(1.0 + 0.01 * (i % 7));
  for (int i = 0; i < 30; ++i) dif.push_back(3.0 + 0.5 * i);
  const ke::Threshold variance = ke::adaptive_threshold(dif, ke::Dispersion::Variance);
  const ke::Threshold printed = ke::adaptive_threshold(dif, ke::Dispersion::Printed);
  for (const ke::Threshold* t : {&variance, &printed})
    for (int T = 1; T < static_cast<int>(dif.size()); ++T)
      EXPECT_NEAR(t->curve[static_cast<std::size_t>(T - 1)],
                  brute_dispersion(dif, T, t == &variance ? ke::Dispersion::Variance : ke::Dispersion::Printed), 1e-9);
  EXPECT_GE(variance.T, 1);
  EXPECT_GE(printed.T, 1);
}

TEST(Threshold, ALongTailPullsTheLiteralReadingsToTheTopValues) {
  // Steps falling off smoothly from a few large ones, as in the CMU clips: a class of one or a
  // few values has almost no dispersion, so the literal readings cut after the top value(s); the
  // within-class reading (2-means) keeps the whole large-step tail together (docs/paper-readings.md).
  std::vector<double> dif;
  for (int i = 0; i < 400; ++i) dif.push_back(0.5 + 0.2 * std::sin(i) + 12.0 * std::exp(-i / 15.0));
  EXPECT_EQ(ke::adaptive_threshold(dif, ke::Dispersion::Printed).T, 1);
  EXPECT_EQ(ke::adaptive_threshold(dif, ke::Dispersion::Variance).T, 3);
  EXPECT_EQ(ke::adaptive_threshold(dif, ke::Dispersion::Within).T, 17);
}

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

TEST(Threshold, DegenerateDifs) {
  EXPECT_EQ(ke::adaptive_threshold({}, ke::Dispersion::Variance).T, 0);
  const ke::Threshold one = ke::adaptive_threshold({4.0}, ke::Dispersion::Variance);
  EXPECT_EQ(one.T, 1);
  EXPECT_DOUBLE_EQ(one.D_T, 4.0);
  const ke::Threshold flat = ke::adaptive_threshold(std::vector<double>(9, 0.0), ke::Dispersion::Variance);
  EXPECT_EQ(flat.T, 1);
  EXPECT_DOUBLE_EQ(flat.D_T, 0.0);
}

TEST(Settings, ValidateSaysWhatIsWrong) {
  ke::Settings settings;
  EXPECT_TRUE(settings.validate().empty());
  settings.frames_per_cluster = -3;
  settings.max_merges_per_iteration = -1;
  const auto problems = settings.validate();
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("frames_per_cluster"), std::string::npos);
  EXPECT_NE(problems[0].find("-3"), std::string::npos);
  EXPECT_NE(problems[1].find("max_merges_per_iteration"), std::string::npos);
  EXPECT_THROW(ke::extract_isodata(ke::synthetic::pose_clip(2, 30, 5).motion, settings), std::invalid_argument);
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
  ke::MotionData motion = ke::synthetic::chain_skeleton(3, 100);
  motion.channels.setConstant(12.5);
  const ke::ExtractionResult result = ke::extract_isodata(motion, {});
  expect_well_formed(motion, result);
  EXPECT_EQ(result.keys, (ke::KeySet{0, 99}));
  EXPECT_DOUBLE_EQ(result.threshold.D_T, 0.0);
  EXPECT_EQ(result.initial_class_count, 1);
  EXPECT_EQ(result.clusters.size(), 1u);
  const ke::ChannelError error = ke::rotation_channel_error(motion, ke::reconstruct(motion, result.keys));
  EXPECT_EQ(error.eq7, -std::numeric_limits<double>::infinity());
}

TEST(Isodata, ShortClips) {
  for (int frames : {0, 1, 2, 3, 24}) {
    ke::MotionData motion = ke::synthetic::chain_skeleton(3, frames);
    for (int f = 0; f < frames; ++f)
      for (int k = 0; k < motion.channel_count(); ++k) motion.channels(f, k) = 10.0 * std::sin(0.4 * f + k);
    const ke::ExtractionResult result = ke::extract_isodata(motion, {});
    expect_well_formed(motion, result);
    switch (frames) {
      case 0: EXPECT_TRUE(result.keys.empty()); break;
      case 1: EXPECT_EQ(result.keys, (ke::KeySet{0})); break;
      case 2: EXPECT_EQ(result.keys, (ke::KeySet{0, 1})); break;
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
  ke::MotionData doubled = clip.motion;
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
  ke::MotionData motion = ke::synthetic::chain_skeleton(2, 200);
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
  ke::MotionData motion = ke::synthetic::chain_skeleton(2, 100);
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
  const ke::MotionData motion = ke::synthetic::wavy_clip(1500, 6);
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
  ke::MotionData motion = ke::synthetic::wavy_clip(120, 3);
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

// The one T-pose test (extract::first_frame_is_tpose, behind `--tpose auto` and `keyscope info`)
// on hand-made matrices: each condition of its rule, failing alone.
TEST(TPose, EveryConditionOfTheRule) {
  ke::ChannelMatrix channels(4, 3);
  channels << 0, 0, 90,   // whole degrees, two of three 0
              30, 5, 10,  // step 0->1: (30 + 5 + 80) / 3 = 38.3
              31, 6, 12,  // later steps: 1.3 and 2.3
              32, 8, 13;
  const std::vector<int> rotations{0, 1, 2};
  EXPECT_TRUE(ke::first_frame_is_tpose(channels, rotations));
  EXPECT_FALSE(ke::first_frame_is_tpose(channels.topRows(2), rotations));  // fewer than 3 frames
  EXPECT_FALSE(ke::first_frame_is_tpose(channels, {}));
  EXPECT_FALSE(ke::first_frame_is_tpose(channels, {7}));  // no such column
  ke::ChannelMatrix fraction = channels;
  fraction(0, 2) = 90.5;
  EXPECT_FALSE(ke::first_frame_is_tpose(fraction, rotations));
  ke::ChannelMatrix not_a_number = channels;
  not_a_number(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ke::first_frame_is_tpose(not_a_number, rotations));
  ke::ChannelMatrix few_zeros = channels;
  few_zeros(0, 1) = 1.0;  // one 0 of three
  EXPECT_FALSE(ke::first_frame_is_tpose(few_zeros, rotations));
  ke::ChannelMatrix large_later_step = channels;
  large_later_step(3, 0) = 92.0;  // a later step of (60 + 2 + 1) / 3 = 21, more than half of 38.3
  EXPECT_FALSE(ke::first_frame_is_tpose(large_later_step, rotations));
  // A later angle wrapping from 179 to -179 is a 2-degree step, not 358.
  ke::ChannelMatrix wrapping = channels;
  wrapping.col(1) << 0, 179, 180, -179;
  EXPECT_TRUE(ke::first_frame_is_tpose(wrapping, rotations));
  // Only the rotation columns count: a position column (here column 1) is not looked at.
  ke::ChannelMatrix position = few_zeros;
  EXPECT_TRUE(ke::first_frame_is_tpose(position, {0, 2}));
}
