#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

#include "keyscope/extract/cubic.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/extract/rotation.hpp"
#include "synthetic.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

// The squared residual of a Hermite with these tangents over the interior samples.
double residual(const std::vector<double>& samples, double out, double in) {
  const int length = static_cast<int>(samples.size()) - 1;
  double sum = 0.0;
  for (int k = 1; k < length; ++k) {
    const double r = samples[k] - ke::hermite_value(samples.front(), out, samples.back(), in, k, length);
    sum += r * r;
  }
  return sum;
}

// A clip of a chain with moving root and joints: smooth, with turns well over 90 degrees.
kb::MotionData moving_chain(int joints, int frames, double speed = 0.045) {
  kb::MotionData motion = ke::synthetic::chain_skeleton(joints, frames);
  for (int f = 0; f < frames; ++f)
    for (int c = 0; c < motion.channel_count(); ++c)
      motion.channels(f, c) = (c < 3 ? 4.0 : 70.0) * std::sin(speed * f * (1.0 + 0.17 * c) + c) + 11.0 * c;
  return motion;
}

// The largest angle, in degrees, between the rotations two reconstructions give each joint.
double largest_rotation_gap(const kb::MotionData& a_motion, const kb::ChannelMatrix& a,
                            const kb::MotionData& b_motion, const kb::ChannelMatrix& b) {
  double worst = 0.0;
  for (int f = 0; f < a.rows(); ++f)
    for (std::size_t j = 0; j < a_motion.joints.size(); ++j)
      worst = std::max(worst, ke::rotation_angle_degrees(ke::joint_quaternion(a_motion.joints[j], a.row(f).data()),
                                                         ke::joint_quaternion(b_motion.joints[j], b.row(f).data())));
  return worst;
}

}  // namespace

TEST(Cubic, TangentsReproduceAHermiteToRounding) {
  for (int length : {3, 4, 9, 40}) {
    std::vector<double> samples;
    for (int k = 0; k <= length; ++k) samples.push_back(ke::hermite_value(-3.5, 0.8, 12.0, -2.25, k, length));
    const std::array<double, 2> tangents = ke::fit_hermite_tangents(samples.data(), 1, length);
    EXPECT_NEAR(tangents[0], 0.8, 1e-10) << length;
    EXPECT_NEAR(tangents[1], -2.25, 1e-10) << length;
  }
}

TEST(Cubic, TangentsAreTheLeastSquaresOptimum) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int length : {3, 5, 17, 60}) {
    std::vector<double> samples;
    for (int k = 0; k <= length; ++k) samples.push_back(std::sin(0.3 * k) * 5.0 + noise(rng));
    const std::array<double, 2> t = ke::fit_hermite_tangents(samples.data(), 1, length);
    const double best = residual(samples, t[0], t[1]);
    for (double step : {1e-3, -1e-3, 0.1, -0.1}) {
      EXPECT_GT(residual(samples, t[0] + step, t[1]), best) << length << " " << step;
      EXPECT_GT(residual(samples, t[0], t[1] + step), best) << length << " " << step;
      EXPECT_GT(residual(samples, t[0] + step, t[1] - step), best) << length << " " << step;
    }
  }
}

TEST(Cubic, ShortSegmentsFitTheirOneFrameAndOtherwiseKeepTheChord) {
  const std::vector<double> two{1.0, 4.0};
  const std::array<double, 2> chord = ke::fit_hermite_tangents(two.data(), 1, 1);
  EXPECT_DOUBLE_EQ(chord[0], 3.0);
  EXPECT_DOUBLE_EQ(chord[1], 3.0);
  const std::vector<double> three{1.0, 7.0, 4.0};
  const std::array<double, 2> fit = ke::fit_hermite_tangents(three.data(), 1, 2);
  EXPECT_NEAR(residual(three, fit[0], fit[1]), 0.0, 1e-24);
}

TEST(Cubic, CurvesPassThroughTheKeysAndTheReconstructionKeepsThem) {
  const kb::MotionData motion = moving_chain(3, 90);
  const kb::KeySet keys{0, 1, 3, 20, 47, 48, 89};
  const std::vector<ke::JointCurve> curves = ke::cubic_curves(motion, keys);
  ASSERT_EQ(curves.size(), motion.joints.size());
  const auto quaternions = ke::continuous_quaternions(motion);
  for (std::size_t j = 0; j < curves.size(); ++j) {
    const ke::JointCurve& curve = curves[j];
    EXPECT_EQ(curve.joint, static_cast<int>(j));
    ASSERT_EQ(curve.rotation.rows(), static_cast<Eigen::Index>(keys.size()));
    EXPECT_EQ(curve.rotation_in.row(0).norm(), 0.0);
    EXPECT_EQ(curve.rotation_out.row(static_cast<Eigen::Index>(keys.size()) - 1).norm(), 0.0);
    for (std::size_t k = 0; k < keys.size(); ++k) {
      EXPECT_EQ(curve.rotation.row(static_cast<Eigen::Index>(k)), quaternions[j].row(keys[k]));
      if (k > 0) {
        EXPECT_GE(curve.rotation.row(static_cast<Eigen::Index>(k)).dot(curve.rotation.row(static_cast<Eigen::Index>(k) - 1)), 0.0);
      }
    }
    EXPECT_EQ(curve.translation.rows(), j == 0 ? static_cast<Eigen::Index>(keys.size()) : 0);
  }
  for (std::size_t k = 0; k < keys.size(); ++k)
    EXPECT_EQ(curves[0].translation.row(static_cast<Eigen::Index>(k)),
              motion.channels.row(keys[k]).head<3>()) << k;
  const kb::ChannelMatrix out = ke::reconstruct(motion, keys, ke::Interpolation::Cubic);
  for (int key : keys) EXPECT_EQ(out.row(key), motion.channels.row(key)) << key;
}

TEST(Cubic, AMotionThatIsAHermitePerSegmentIsReproduced) {
  // Root translation a Hermite per segment (tangents breaking at the keys); a joint's rotation
  // that is the normalised Hermite of two quaternions' components with zero length change is
  // not available, so the rotation case is a turn held still (a constant is a Hermite too).
  kb::MotionData motion = ke::synthetic::chain_skeleton(2, 61);
  const kb::KeySet keys{0, 17, 40, 60};
  const double values[4] = {0.0, 30.0, -12.0, 5.0};
  const double outs[3] = {2.0, -4.0, 0.5}, ins[3] = {-1.0, 3.0, 1.5};
  for (std::size_t k = 0; k + 1 < keys.size(); ++k)
    for (int f = keys[k]; f <= keys[k + 1]; ++f)
      for (int axis = 0; axis < 3; ++axis)
        motion.channels(f, axis) = (axis + 1.0) * ke::hermite_value(values[k], outs[k], values[k + 1], ins[k],
                                                                      f - keys[k], keys[k + 1] - keys[k]);
  for (int f = 0; f < 61; ++f) motion.channels.row(f).tail<6>() << 20, -35, 140, 5, 7, -9;
  const kb::ChannelMatrix out = ke::reconstruct(motion, keys, ke::Interpolation::Cubic);
  EXPECT_LT((out - motion.channels).cwiseAbs().maxCoeff(), 1e-9);
  const std::vector<ke::JointCurve> curves = ke::cubic_curves(motion, keys);
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    EXPECT_NEAR(curves[0].translation_out(static_cast<Eigen::Index>(k), 2), 3.0 * outs[k], 1e-9);
    EXPECT_NEAR(curves[0].translation_in(static_cast<Eigen::Index>(k) + 1, 1), 2.0 * ins[k], 1e-9);
  }
}

TEST(Cubic, FitsASmoothTurnFarBetterThanSlerp) {
  const kb::MotionData motion = moving_chain(3, 121, 0.015);
  const kb::KeySet keys{0, 30, 60, 90, 120};
  const auto gap = [&](ke::Interpolation interpolation) {
    return largest_rotation_gap(motion, ke::reconstruct(motion, keys, interpolation), motion, motion.channels);
  };
  EXPECT_LT(gap(ke::Interpolation::Cubic), 0.25 * gap(ke::Interpolation::Slerp));
}

TEST(Cubic, RewritingTheClipWithoutChangingTheMotionKeepsTheReconstruction) {
  const kb::MotionData motion = moving_chain(3, 80);
  const kb::KeySet keys{0, 13, 14, 40, 79};
  const kb::ChannelMatrix reference = ke::reconstruct(motion, keys, ke::Interpolation::Cubic);
  // 1. Whole turns and the other Euler triple of the same rotation, on scattered frames (each
  //    flips the sign of the joint's quaternion or not).
  kb::MotionData rewritten = motion;
  for (int f = 0; f < 80; f += 3)
    for (std::size_t j = 0; j < motion.joints.size(); ++j) {
      const kb::JointChannels& joint = motion.joints[j];
      std::array<int, 3> columns{};
      std::array<double, 3> triple{};
      for (std::size_t i = 0; i < 3; ++i) {
        columns[i] = joint.rotation_column[static_cast<std::size_t>(joint.rotation_order[i])];
        triple[i] = rewritten.channels(f, columns[i]);
      }
      if ((f + static_cast<int>(j)) % 2 == 0) triple = ke::equivalent_triple(triple);
      triple[f % 3] += (f % 4 == 0 ? 360.0 : -720.0);
      for (std::size_t i = 0; i < 3; ++i) rewritten.channels(f, columns[i]) = triple[i];
    }
  const kb::ChannelMatrix wrapped = ke::reconstruct(rewritten, keys, ke::Interpolation::Cubic);
  EXPECT_LT(largest_rotation_gap(motion, reference, rewritten, wrapped), 1e-7);
  // 2. Every joint's rotation written in another channel order (X Y Z instead of Z X Y), with
  //    the columns in a new place.
  kb::MotionData reordered = motion;
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    kb::JointChannels& joint = reordered.joints[j];
    const int first = 3 + 3 * static_cast<int>(j);
    joint.rotation_order = {kb::Axis::X, kb::Axis::Y, kb::Axis::Z};
    joint.rotation_column = {first, first + 1, first + 2};
    for (int f = 0; f < 80; ++f) {
      const Eigen::Quaterniond q = ke::joint_quaternion(motion.joints[j], motion.channels.row(f).data());
      const Eigen::Vector3d xyz = q.toRotationMatrix().eulerAngles(0, 1, 2) * (180.0 / 3.14159265358979323846);
      for (int i = 0; i < 3; ++i) reordered.channels(f, first + i) = xyz[i];
    }
  }
  const kb::ChannelMatrix reordered_out = ke::reconstruct(reordered, keys, ke::Interpolation::Cubic);
  EXPECT_LT(largest_rotation_gap(motion, reference, reordered, reordered_out), 1e-7);
  // The root's translation is untouched by either rewriting.
  EXPECT_LT((wrapped.leftCols<3>() - reference.leftCols<3>()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((reordered_out.leftCols<3>() - reference.leftCols<3>()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Cubic, JointsWithoutThreeRotationChannelsHaveNoRotationCurve) {
  kb::MotionData motion = ke::synthetic::one_joint(10, 2);
  for (int f = 0; f < 10; ++f) motion.channels.row(f) << 3.0 * f, -f;
  const std::vector<ke::JointCurve> curves = ke::cubic_curves(motion, {0, 9});
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_EQ(curves[0].rotation.rows(), 0);
  EXPECT_EQ(curves[0].translation.rows(), 0);
  // Their channels stay linear (exact on this ramp).
  EXPECT_LT((ke::reconstruct(motion, {0, 9}, ke::Interpolation::Cubic) - motion.channels).cwiseAbs().maxCoeff(), 1e-12);
}
