// Eq. 1's rotation reading (`--distance rotation`, FrameMetric::Rotation) on the CMU clips:
// the distance against an independent computation, its immunity to the choice of Euler triple,
// and Eq. 2 under a joint held at gimbal lock with compensating swings (built at test time).
#include <gtest/gtest.h>

#include "../bandai_namco.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "cmu_motion.hpp"
#include "keyscope/extract/distance.hpp"
#include "keyscope/extract/isodata.hpp"
#include "keyscope/extract/rotation.hpp"
#include "keyscope/motion/bvh_reader.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// The joint's Euler angles of frame f, in its channel order.
std::array<double, 3> triple(const kb::MotionData& motion, const kb::JointChannels& joint, int f) {
  std::array<double, 3> t{};
  for (int k = 0; k < joint.rotation_count; ++k)
    t[static_cast<std::size_t>(k)] =
        motion.channels(f, joint.rotation_column[static_cast<std::size_t>(joint.rotation_order[static_cast<std::size_t>(k)])]);
  return t;
}

void set_triple(kb::MotionData& motion, const kb::JointChannels& joint, int f, const std::array<double, 3>& t) {
  for (int k = 0; k < joint.rotation_count; ++k)
    motion.channels(f, joint.rotation_column[static_cast<std::size_t>(joint.rotation_order[static_cast<std::size_t>(k)])]) =
        t[static_cast<std::size_t>(k)];
}

// The joint's rotation matrix by AngleAxis products in channel order (not rotation.hpp's code).
Eigen::Matrix3d joint_matrix(const kb::MotionData& motion, const kb::JointChannels& joint, int f) {
  const std::array<double, 3> t = triple(motion, joint, f);
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (int k = 0; k < joint.rotation_count; ++k)
    r = r * Eigen::AngleAxisd(t[static_cast<std::size_t>(k)] * kDegree,
                              Eigen::Vector3d::Unit(static_cast<int>(joint.rotation_order[static_cast<std::size_t>(k)])))
                .toRotationMatrix();
  return r;
}

// sum_t w_t * angle(R_a,t^T R_b,t), degrees, by Eigen's AngleAxis.
double expected_rotation_distance(const kb::MotionData& motion, const std::vector<double>& w, int a, int b) {
  double total = 0.0;
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    const kb::JointChannels& joint = motion.joints[j];
    if (!joint.has_rotation() || w[j] == 0.0) continue;
    const Eigen::Matrix3d relative = joint_matrix(motion, joint, a).transpose() * joint_matrix(motion, joint, b);
    total += w[j] * Eigen::AngleAxisd(relative).angle() / kDegree;
  }
  return total;
}

ke::Settings rotation_settings(const kb::MotionData& motion) {
  ke::Settings settings;
  settings.distance = ke::FrameMetric::Rotation;
  settings.skip_leading_frames = ke::leading_tpose_frames(motion);
  return settings;
}

class RotationReading : public ::testing::TestWithParam<const char*> {};

TEST_P(RotationReading, DistanceIsTheWeightedAngleOfEachJointsRelativeRotation) {
  const kb::MotionData motion = keyscope::testing::load_cmu_motion(GetParam());
  ASSERT_GT(motion.frame_count(), 1000);
  const std::vector<double> w = ke::hierarchy_weights(motion);
  const ke::FrameDistance distance(motion, w, ke::AngleDifference::Wrapped, ke::FrameMetric::Rotation);
  const int n = motion.frame_count();
  const std::vector<double> dif = distance.adjacent_differences();
  ASSERT_EQ(static_cast<int>(dif.size()), n - 1);
  for (const auto& [a, b] : std::vector<std::pair<int, int>>{
           {1, 2}, {100, 101}, {n / 2, n / 2 + 1}, {n - 2, n - 1}, {5, 300}, {1, n - 1}, {n / 3, 2 * n / 3}}) {
    const double expected = expected_rotation_distance(motion, w, a, b);
    ASSERT_GT(expected, 0.0);
    EXPECT_NEAR(distance(distance.row(a), distance.row(b)), expected, 1e-9 * std::max(1.0, expected))
        << a << " " << b;
    EXPECT_NEAR(distance(distance.row(b), distance.row(a)), expected, 1e-9 * std::max(1.0, expected));
    if (b == a + 1) {
      EXPECT_EQ(dif[static_cast<std::size_t>(a)], distance(distance.row(a), distance.row(b)));
    }
  }
  // Eq. 4's unweighted sum: every w_t = 1.
  const std::vector<double> ones(motion.joints.size(), 1.0);
  EXPECT_NEAR(distance.unweighted(distance.row(10), distance.row(40)), expected_rotation_distance(motion, ones, 10, 40),
              1e-8);
  // A frame is at 0 from itself, and the Euler reading is another number.
  EXPECT_EQ(distance(distance.row(7), distance.row(7)), 0.0);
  const ke::FrameDistance euler(motion, w, ke::AngleDifference::Wrapped, ke::FrameMetric::Euler);
  EXPECT_GT(std::abs(euler(euler.row(5), euler.row(300)) - distance(distance.row(5), distance.row(300))), 0.1);
}

// Every odd frame's triples replaced by the equivalent ones (a + 180, 180 - b, c + 180), wrapped
// into (-180, 180]: the same rotations, so the same Dif and the same keys under `rotation`;
// under `euler` Dif jumps by hundreds of degrees.
TEST_P(RotationReading, EquivalentTriplesGiveTheSameDifAndKeys) {
  const kb::MotionData motion = keyscope::testing::load_cmu_motion(GetParam());
  ASSERT_GT(motion.frame_count(), 1000);
  kb::MotionData flipped = motion;
  for (int f = 1; f < motion.frame_count(); f += 2)
    for (const kb::JointChannels& joint : motion.joints) {
      if (joint.rotation_count != 3) continue;
      std::array<double, 3> e = ke::equivalent_triple(triple(motion, joint, f));
      for (double& angle : e) angle = ke::wrap_degrees(angle);
      set_triple(flipped, joint, f, e);
    }
  ASSERT_GT((flipped.channels - motion.channels).cwiseAbs().maxCoeff(), 90.0);
  const ke::Settings settings = rotation_settings(motion);
  const ke::ExtractionResult original = ke::extract_isodata(motion, settings);
  const ke::ExtractionResult equivalent = ke::extract_isodata(flipped, settings);
  ASSERT_EQ(original.dif.size(), equivalent.dif.size());
  for (std::size_t i = 0; i < original.dif.size(); ++i)
    ASSERT_NEAR(original.dif[i], equivalent.dif[i], 1e-9 * std::max(1.0, original.dif[i])) << i;
  EXPECT_EQ(original.threshold.T, equivalent.threshold.T);
  EXPECT_NEAR(original.threshold.D_T, equivalent.threshold.D_T, 1e-9);
  EXPECT_EQ(original.keys, equivalent.keys);
  EXPECT_EQ(original.cluster, equivalent.cluster);

  ke::Settings euler = settings;
  euler.distance = ke::FrameMetric::Euler;
  const ke::ExtractionResult euler_flipped = ke::extract_isodata(flipped, euler);
  double largest_change = 0.0;
  const ke::ExtractionResult euler_original = ke::extract_isodata(motion, euler);
  for (std::size_t i = 0; i < euler_original.dif.size(); ++i)
    largest_change = std::max(largest_change, std::abs(euler_flipped.dif[i] - euler_original.dif[i]));
  EXPECT_GT(largest_change, 50.0) << "the Euler reading sees the other triples";
}

INSTANTIATE_TEST_SUITE_P(Cmu, RotationReading, ::testing::Values("01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"));

// A clip with one joint held near gimbal lock (middle angle 90 +- 0.4 degrees, so the outer two
// axes nearly coincide) and turning slowly, its triple written two ways: `clean` splits the turn
// evenly between the outer angles; `swung` adds, during `swing_frames` frames, a split that
// swings by 60..130 degrees from one frame to the next in compensating directions, so that the
// composed rotation is all but the clean one (as a converter near the singularity writes it).
struct GimbalClips {
  kb::MotionData clean;
  kb::MotionData swung;
  int first_swing = 0;
  int swing_frames = 0;
};

GimbalClips gimbal_clips(const kb::MotionData& motion, std::size_t joint_index) {
  const kb::JointChannels& joint = motion.joints[joint_index];
  // With the middle angle at 90 degrees the rotation depends on a + sign * c alone.
  const std::array<double, 3> first{10.0, 90.0, 0.0}, plus{0.0, 90.0, 10.0};
  const double sign =
      ke::rotation_angle_degrees(ke::euler_quaternion(joint.rotation_order, 3, first.data()),
                                 ke::euler_quaternion(joint.rotation_order, 3, plus.data())) < 1e-9
          ? 1.0
          : -1.0;
  GimbalClips clips{motion, motion, motion.frame_count() / 3, 24};
  for (int f = 0; f < motion.frame_count(); ++f) {
    const double turn = triple(motion, joint, f)[0];  // the joint's own first angle: a slow turn
    const double middle = 90.0 + 0.4 * std::sin(2.0 * std::numbers::pi * f / 97.0);
    set_triple(clips.clean, joint, f, {0.5 * turn, middle, sign * 0.5 * turn});
    double swing = 0.0;
    if (f >= clips.first_swing && f < clips.first_swing + clips.swing_frames)
      swing = ((f % 2) != 0 ? 1.0 : -1.0) * (30.0 + 35.0 * (0.5 + 0.5 * std::sin(0.37 * f)));
    set_triple(clips.swung, joint, f, {0.5 * turn + swing, middle, sign * (0.5 * turn - swing)});
  }
  return clips;
}

TEST(RotationReadingGimbalLock, CompensatingSwingsDoNotCollapseEq2UnderRotation) {
  const kb::MotionData motion = keyscope::testing::load_cmu_motion("01_01.bvh");
  ASSERT_GT(motion.frame_count(), 1000);
  const std::size_t hips = 0;
  ASSERT_EQ(motion.joints[hips].rotation_count, 3);
  const GimbalClips clips = gimbal_clips(motion, hips);

  // The construction: the swung joint is within ~1 degree of the clean one, yet its Euler
  // triple steps by 60..130 degrees in two channels.
  const std::vector<double> w = ke::hierarchy_weights(motion);
  std::vector<double> hips_only(motion.joints.size(), 0.0);
  hips_only[hips] = 1.0;
  double largest_offset = 0.0;
  for (int f = clips.first_swing; f < clips.first_swing + clips.swing_frames; ++f)
    largest_offset = std::max(largest_offset, ke::rotation_angle_degrees(
        ke::joint_quaternion(motion.joints[hips], clips.clean.channels.row(f).data()),
        ke::joint_quaternion(motion.joints[hips], clips.swung.channels.row(f).data())));
  EXPECT_GT(largest_offset, 0.05);
  EXPECT_LT(largest_offset, 1.5);
  const ke::FrameDistance swung_euler(clips.swung, hips_only, ke::AngleDifference::Wrapped, ke::FrameMetric::Euler);
  double smallest_swing_step = 1e9;
  for (int f = clips.first_swing; f + 1 < clips.first_swing + clips.swing_frames; ++f)
    smallest_swing_step = std::min(smallest_swing_step, swung_euler(swung_euler.row(f), swung_euler.row(f + 1)));
  EXPECT_GT(smallest_swing_step, 60.0);

  ke::Settings euler;
  euler.skip_leading_frames = ke::leading_tpose_frames(motion);
  ke::Settings rotation = euler;
  rotation.distance = ke::FrameMetric::Rotation;

  // Euler: the swing steps are Eq. 2's upper class; T is at most their number, D_T the hips'
  // weighted swing, far above the clean clip's.
  const ke::ExtractionResult euler_clean = ke::extract_isodata(clips.clean, euler);
  const ke::ExtractionResult euler_swung = ke::extract_isodata(clips.swung, euler);
  EXPECT_GT(euler_clean.threshold.T, 10 * clips.swing_frames);
  EXPECT_LE(euler_swung.threshold.T, clips.swing_frames + 1);  // the swing's steps, in and out
  EXPECT_GT(euler_swung.threshold.D_T, 0.5 * w[hips] * smallest_swing_step);
  EXPECT_GT(euler_swung.threshold.D_T, 5.0 * euler_clean.threshold.D_T);

  // Rotation: T, D_T and the key count within 15% of the clean clip's.
  const ke::ExtractionResult rotation_clean = ke::extract_isodata(clips.clean, rotation);
  const ke::ExtractionResult rotation_swung = ke::extract_isodata(clips.swung, rotation);
  EXPECT_GT(rotation_clean.threshold.T, 10 * clips.swing_frames);
  EXPECT_NEAR(rotation_swung.threshold.T, rotation_clean.threshold.T, 0.15 * rotation_clean.threshold.T);
  EXPECT_NEAR(rotation_swung.threshold.D_T, rotation_clean.threshold.D_T, 0.15 * rotation_clean.threshold.D_T);
  EXPECT_NEAR(static_cast<double>(rotation_swung.keys.size()), static_cast<double>(rotation_clean.keys.size()),
              0.15 * static_cast<double>(rotation_clean.keys.size()));
}

// The Bandai Namco clips (30 Hz, ZXY, hips near X = 90 in places): under `rotation` Eq. 2 does
// not collapse to the handful of gimbal-lock steps. Not in the repository (CC BY-NC): skipped
// when the folder is absent.
TEST(RotationReadingCorpus, BandaiNamcoThresholdsDoNotCollapse) {
  const std::vector<std::filesystem::path> corpus = keyscope::test::bandai_namco_clips();
  SKIP_WITHOUT_BANDAI_NAMCO(corpus);
  for (const std::filesystem::path& path : corpus) {
    const auto read = keyscope::motion::read_bvh_file(path.string());
    ASSERT_TRUE(read.ok()) << path;
    const kb::MotionData motion = keyscope::motion::to_motion_data(*read.clip);
    const ke::ExtractionResult result = ke::extract_isodata(motion, rotation_settings(motion));
    EXPECT_GT(result.threshold.T, 3) << path.filename();
  }
}

}  // namespace
