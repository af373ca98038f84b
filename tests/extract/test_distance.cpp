#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "keyscope/extract/distance.hpp"
#include "keyscope/extract/settings.hpp"
#include "synthetic.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

TEST(Weights, HierarchyWeighsParentsMoreEqualIsFlatCustomByName) {
  const kb::MotionData motion = ke::synthetic::chain_skeleton(3, 2);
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
  kb::MotionData motion = ke::synthetic::chain_skeleton(2, 2);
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
  kb::MotionData motion = ke::synthetic::chain_skeleton(2, 3);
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
