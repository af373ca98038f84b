// The glitch detector and its bridge (extract/glitches.hpp), on hand-made clips whose answer
// is known.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "keyscope/extract/glitches.hpp"
#include "keyscope/extract/rotation.hpp"
#include "synthetic.hpp"

namespace keyscope::extract {
namespace {

using synthetic::one_joint;

// A calm joint (a slow 0.2 degree per frame drift) for the glitch detector.
base::MotionData calm_joint(int frames) {
  base::MotionData motion = one_joint(frames);
  for (int f = 0; f < frames; ++f) {
    motion.channels(f, 0) = 0.2 * f;
    motion.channels(f, 1) = 5.0 + 0.1 * f;
    motion.channels(f, 2) = -3.0;
  }
  return motion;
}

TEST(Glitches, OneToThreeFramesAwayAndBackAreFound) {
  for (int length = 1; length <= 3; ++length) {
    base::MotionData motion = calm_joint(200);
    for (int f = 100; f < 100 + length; ++f) motion.channels(f, 1) += 120.0;  // the thumb turns 120 and back
    const std::vector<Glitch> glitches = find_glitches(motion);
    ASSERT_EQ(glitches.size(), 1u) << length;
    EXPECT_EQ(glitches[0].joint, 0);
    EXPECT_EQ(glitches[0].first_frame, 100);
    EXPECT_EQ(glitches[0].frames, length);
    EXPECT_NEAR(glitches[0].size_degrees, 120.0, 1.0);
  }
}

TEST(Glitches, LongerExcursionsSwingsAndRepresentationsAreNotGlitches) {
  base::MotionData four = calm_joint(200);
  for (int f = 100; f < 104; ++f) four.channels(f, 1) += 120.0;  // four frames: a held pose, not a glitch
  EXPECT_TRUE(find_glitches(four).empty());
  base::MotionData stays = calm_joint(200);
  for (int f = 100; f < 200; ++f) stays.channels(f, 1) += 120.0;  // jumps and stays: a cut, not a glitch
  EXPECT_TRUE(find_glitches(stays).empty());
  // A fast kick: 60 degrees out and back over 6 frames, stepping evenly.
  base::MotionData kick = calm_joint(200);
  for (int f = 100; f <= 106; ++f) kick.channels(f, 1) += 60.0 * (1.0 - std::abs(f - 103) / 3.0);
  EXPECT_TRUE(find_glitches(kick).empty());
  // The same rotations written as wraps and in the other form on one frame: no motion at all.
  base::MotionData rewritten = calm_joint(200);
  std::array<double, 3> t{rewritten.channels(100, 0), rewritten.channels(100, 1), rewritten.channels(100, 2)};
  t = equivalent_triple(t);
  for (int k = 0; k < 3; ++k) rewritten.channels(100, k) = t[static_cast<std::size_t>(k)] + 360.0;
  EXPECT_TRUE(find_glitches(rewritten).empty());
  // Gimbal lock: X at 90 in ZXY, Z and Y swinging 130 degrees against each other while the
  // rotation stands still (at X = 90, Rz(a) Rx(90) Ry(b) depends on a + b only).
  base::MotionData locked = calm_joint(200);
  for (int f = 0; f < 200; ++f) {
    locked.channels(f, 1) = 90.0;
    const double swing = (f % 3 == 1) ? 65.0 : 0.0;
    locked.channels(f, 0) = 10.0 + swing;
    locked.channels(f, 2) = 20.0 - swing;
  }
  EXPECT_TRUE(find_glitches(locked).empty());
}

TEST(Glitches, BridgingDrawsTheLineFromTheFrameBeforeToTheFrameAfter) {
  base::MotionData motion = calm_joint(50);
  const base::ChannelMatrix clean = motion.channels;
  for (int f = 20; f < 23; ++f) motion.channels(f, 1) += 150.0;
  const std::vector<Glitch> glitches = find_glitches(motion);
  ASSERT_EQ(glitches.size(), 1u);
  bridge_glitches(motion.channels, motion.joints, glitches);
  // The calm joint moves linearly, so the line over the glitch is the clean motion itself.
  EXPECT_LT((motion.channels - clean).cwiseAbs().maxCoeff(), 1e-12);
  // Out of range glitches are ignored.
  base::ChannelMatrix copy = motion.channels;
  bridge_glitches(copy, motion.joints, {{0, 0, 2, 100.0}, {3, 10, 1, 100.0}, {0, 49, 1, 100.0}});
  EXPECT_EQ(copy, motion.channels);
}

}  // namespace
}  // namespace keyscope::extract
