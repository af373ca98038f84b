// The Euler filter (extract/continuous.hpp), on hand-made clips whose answer is known.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "keyscope/extract/continuous.hpp"
#include "keyscope/extract/rotation.hpp"
#include "synthetic.hpp"

namespace keyscope::extract {
namespace {

using synthetic::one_joint;

double wrap180(double degrees) {  // into (-180, 180]
  double w = std::fmod(degrees, 360.0);
  if (w > 180.0) w -= 360.0;
  if (w <= -180.0) w += 360.0;
  return w;
}

Eigen::Quaterniond rotation_at(const base::MotionData& motion, int frame) {
  return joint_quaternion(motion.joints[0], motion.channels.row(frame).data());
}

// A slow smooth turn of the joint: Z from 150 to 230 degrees, X and Y gently moving.
base::MotionData smooth_turn(int frames) {
  base::MotionData motion = one_joint(frames);
  for (int f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / (frames - 1);
    motion.channels(f, 0) = 150.0 + 80.0 * t;
    motion.channels(f, 1) = 20.0 * std::sin(3.0 * t);
    motion.channels(f, 2) = -30.0 + 10.0 * t;
  }
  return motion;
}

TEST(Continuity, WrapsAreRemovedAndThePosesKept) {
  const base::MotionData truth = smooth_turn(50);
  base::MotionData written = truth;
  for (int f = 0; f < 50; ++f) written.channels(f, 0) = wrap180(truth.channels(f, 0));  // 179 -> -179
  const base::AngleContinuity report = make_angles_continuous(written.channels, written.joints);
  EXPECT_EQ(report.wraps, 1);
  EXPECT_EQ(report.flips, 0);
  EXPECT_GT(report.changed_values, 0);
  // Most frames are written past 180 (-180 .. -130), so the kept sequence is the file's there and
  // the frames before 180 are shifted by a turn: the same curve, 360 lower.
  for (int f = 0; f < 50; ++f) {
    EXPECT_NEAR(written.channels(f, 0), truth.channels(f, 0) - 360.0, 1e-9) << f;
    EXPECT_LT(rotation_angle_degrees(rotation_at(truth, f), rotation_at(written, f)), 1e-9);
  }
  for (int f = 1; f < 50; ++f) EXPECT_LT(std::abs(written.channels(f, 0) - written.channels(f - 1, 0)), 5.0);
}

TEST(Continuity, FlipsAreRemovedWhicheverFormTheFileWrites) {
  const base::MotionData truth = smooth_turn(41);
  base::MotionData written = truth;
  // Every other frame in the other form, every angle wrapped into (-180, 180].
  for (int f = 0; f < 41; ++f) {
    std::array<double, 3> t{truth.channels(f, 0), truth.channels(f, 1), truth.channels(f, 2)};
    if (f % 2 == 1) t = equivalent_triple(t);
    for (int k = 0; k < 3; ++k) written.channels(f, k) = wrap180(t[static_cast<std::size_t>(k)]);
  }
  const base::AngleContinuity report = make_angles_continuous(written.channels, written.joints);
  EXPECT_EQ(report.flips, 40);  // every frame switched form from the one before
  for (int f = 0; f < 41; ++f) {
    EXPECT_LT(rotation_angle_degrees(rotation_at(truth, f), rotation_at(written, f)), 1e-9) << f;
    if (f > 0) {
      for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(written.channels(f, k) - written.channels(f - 1, k)), 5.0);
    }
  }
  // The even frames (21 of 41) hold the file's form: the filtered sequence is the truth, up to
  // whole turns per channel.
  for (int k = 0; k < 3; ++k) {
    const double turns = (written.channels(0, k) - truth.channels(0, k)) / 360.0;
    EXPECT_NEAR(turns, std::round(turns), 1e-12);
    for (int f = 0; f < 41; ++f)
      EXPECT_NEAR(written.channels(f, k), truth.channels(f, k) + 360.0 * std::round(turns), 1e-9);
  }
}

TEST(Continuity, AContinuousFileKeepsItsNumbersBitForBit) {
  const base::MotionData truth = smooth_turn(30);
  base::MotionData written = truth;
  const base::AngleContinuity report = make_angles_continuous(written.channels, written.joints);
  EXPECT_EQ(report.wraps, 0);
  EXPECT_EQ(report.flips, 0);
  EXPECT_EQ(report.changed_values, 0);
  EXPECT_EQ(written.channels, truth.channels);
}

TEST(Continuity, OneAndTwoChannelJointsAreOnlyUnwrapped) {
  for (int count : {1, 2}) {
    base::MotionData motion = one_joint(6, count);
    for (int f = 0; f < 6; ++f)
      for (int k = 0; k < count; ++k) motion.channels(f, k) = wrap180(170.0 + 4.0 * f);  // 170 .. 190
    make_angles_continuous(motion.channels, motion.joints);
    for (int f = 1; f < 6; ++f)
      for (int k = 0; k < count; ++k)
        EXPECT_NEAR(motion.channels(f, k) - motion.channels(f - 1, k), 4.0, 1e-9) << count << " " << f;
  }
}

TEST(Continuity, NonFiniteFramesAreLeftAlone) {
  base::MotionData motion = smooth_turn(10);
  for (int f = 0; f < 10; ++f) motion.channels(f, 0) = wrap180(motion.channels(f, 0) + 25.0);
  motion.channels(4, 1) = std::numeric_limits<double>::quiet_NaN();
  const base::ChannelMatrix before = motion.channels;
  make_angles_continuous(motion.channels, motion.joints);
  EXPECT_TRUE(std::isnan(motion.channels(4, 1)));
  EXPECT_EQ(motion.channels(4, 0), before(4, 0));
  for (int f = 0; f < 10; ++f)
    if (f != 4) {
      EXPECT_LT(rotation_angle_degrees(joint_quaternion(motion.joints[0], before.row(f).data()),
                                       joint_quaternion(motion.joints[0], motion.channels.row(f).data())),
                1e-9);
    }
}

}  // namespace
}  // namespace keyscope::extract
