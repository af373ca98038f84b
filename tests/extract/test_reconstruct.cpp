#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "keyscope/extract/distance.hpp"
#include "keyscope/extract/error.hpp"
#include "keyscope/extract/continuous.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "synthetic.hpp"
#include "words_round_trip.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

Eigen::Quaterniond zxy(double z, double x, double y) {
  constexpr double r = 3.14159265358979323846 / 180.0;
  return Eigen::Quaterniond(Eigen::AngleAxisd(z * r, Eigen::Vector3d::UnitZ())) *
         Eigen::Quaterniond(Eigen::AngleAxisd(x * r, Eigen::Vector3d::UnitX())) *
         Eigen::Quaterniond(Eigen::AngleAxisd(y * r, Eigen::Vector3d::UnitY()));
}

}  // namespace

TEST(Reconstruct, LinearIsExactAtKeysAndOnALinearRamp) {
  kb::MotionData motion = ke::synthetic::chain_skeleton(2, 11);
  for (int f = 0; f < 11; ++f)
    for (int k = 0; k < motion.channel_count(); ++k) motion.channels(f, k) = 3.0 * f - k;
  const kb::ChannelMatrix out = ke::reconstruct(motion, {0, 10});
  EXPECT_TRUE(out.isApprox(motion.channels, 1e-12));
  const ke::ChannelError error = ke::rotation_channel_error(motion, out);
  EXPECT_LT(error.eq7, -20.0);  // rounding only
  EXPECT_EQ(error.columns, motion.rotation_columns());
}

TEST(Reconstruct, HoldsTheEndKeysOutsideTheKeyRange) {
  ke::synthetic::PoseClip clip = ke::synthetic::pose_clip(3, 10, 5);
  const kb::ChannelMatrix out = ke::reconstruct(clip.motion, {4, 20});
  for (int f = 0; f < 4; ++f) EXPECT_EQ(out.row(f), clip.motion.channels.row(4));
  for (int f = 20; f < clip.motion.frame_count(); ++f) EXPECT_EQ(out.row(f), clip.motion.channels.row(20));
}

TEST(Reconstruct, RejectsBadKeySets) {
  ke::synthetic::PoseClip clip = ke::synthetic::pose_clip(2, 5, 2);
  EXPECT_THROW(ke::reconstruct(clip.motion, {}), std::invalid_argument);
  EXPECT_THROW(ke::reconstruct(clip.motion, {3, 3}), std::invalid_argument);
  EXPECT_THROW(ke::reconstruct(clip.motion, {5, 2}), std::invalid_argument);
  EXPECT_THROW(ke::reconstruct(clip.motion, {0, 12}), std::invalid_argument);
  EXPECT_THROW(ke::reconstruct(clip.motion, {-1, 3}), std::invalid_argument);
  kb::MotionData empty = ke::synthetic::chain_skeleton(1, 0);
  EXPECT_EQ(ke::reconstruct(empty, {}).rows(), 0);
}

TEST(Reconstruct, EveryInterpolationIsExactAtEveryKey) {
  ke::synthetic::PoseClip clip = ke::synthetic::pose_clip(4, 12, 9);
  const kb::KeySet keys{0, 7, 19, 30, 44, clip.motion.frame_count() - 1};
  for (ke::Interpolation interpolation : {ke::Interpolation::Linear, ke::Interpolation::Slerp, ke::Interpolation::Cubic}) {
    const kb::ChannelMatrix out = ke::reconstruct(clip.motion, keys, interpolation);
    ASSERT_TRUE(out.allFinite());
    for (int key : keys) EXPECT_EQ(out.row(key), clip.motion.channels.row(key)) << key;
  }
}

TEST(Reconstruct, SlerpFollowsTheJointRotationOrder) {
  kb::MotionData motion = ke::synthetic::chain_skeleton(1, 9);
  // Joint 0: Z at column 3, X at 4, Y at 5; order Z X Y.
  motion.channels.row(0) << 0, 0, 0, 10, 70, -20;
  motion.channels.row(8) << 0, 0, 0, 80, -30, 45;
  const kb::ChannelMatrix out = ke::reconstruct(motion, {0, 8}, ke::Interpolation::Slerp);
  const Eigen::Quaterniond a = zxy(10, 70, -20), b = zxy(80, -30, 45);
  for (int f = 1; f < 8; ++f) {
    const Eigen::Quaterniond expected = a.slerp(f / 8.0, b);
    const Eigen::Quaterniond got = zxy(out(f, 3), out(f, 4), out(f, 5));
    EXPECT_NEAR(std::abs(expected.dot(got)), 1.0, 1e-9) << f;
  }
}

TEST(Reconstruct, AWrapIsTheLongWayForLinearOnTheFilesNumbersOnlyAndNeverForSlerp) {
  // A turn about Z from 170 to 190 degrees, written the way CMU files do: 170 .. 180, -179 .. -170.
  kb::MotionData motion = ke::synthetic::chain_skeleton(1, 21);
  for (int f = 0; f <= 20; ++f) motion.channels(f, 3) = ke::wrap_degrees(170.0 + f);
  const auto worst = [](const kb::ChannelMatrix& got, const kb::MotionData& truth) {
    double w = 0.0;
    for (int f = 0; f <= 20; ++f) w = std::max(w, std::abs(ke::wrap_degrees(got(f, 3) - truth.channels(f, 3))));
    return w;
  };
  // On the file's numbers (what `--euler-filter off` keeps), linear interpolation turns the long
  // way round; slerp does not.
  EXPECT_GT(worst(ke::reconstruct(motion, {0, 20}, ke::Interpolation::Linear), motion), 150.0);
  EXPECT_LT(worst(ke::reconstruct(motion, {0, 20}, ke::Interpolation::Slerp), motion), 1e-6);
  // Every command reads a clip through the Euler filter first: then linear goes the short way
  // too (the turn is linear in time, so the reconstruction is exact), and so does slerp.
  kb::MotionData continuous = motion;
  ke::make_angles_continuous(continuous.channels, continuous.joints);
  EXPECT_LT(worst(ke::reconstruct(continuous, {0, 20}, ke::Interpolation::Linear), motion), 1e-9);
  EXPECT_LT(worst(ke::reconstruct(continuous, {0, 20}, ke::Interpolation::Slerp), motion), 1e-6);
}

TEST(Reconstruct, InterpolationWordsParseBack) {
  ke::testing::expect_words_round_trip({ke::Interpolation::Linear, ke::Interpolation::Slerp, ke::Interpolation::Cubic});
  ke::Interpolation interpolation = ke::Interpolation::Linear;
  EXPECT_TRUE(ke::parse_interpolation("slerp", interpolation));
  EXPECT_EQ(interpolation, ke::Interpolation::Slerp);
  EXPECT_FALSE(ke::parse_interpolation("bezier", interpolation));
  EXPECT_EQ(interpolation, ke::Interpolation::Slerp);
  EXPECT_TRUE(ke::parse_interpolation("cubic", interpolation));
  EXPECT_EQ(interpolation, ke::Interpolation::Cubic);
}
