// Forward kinematics: invariants on the real clips, known answers on hand-built ones.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>
#include <vector>
#include <cmath>
#include <numbers>
#include <string>

#include "bvh_test_util.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/motion/forward_kinematics.hpp"

namespace keyscope::motion {
namespace {

Clip read_cmu(const std::string& name) {
  BvhReadResult result = read_bvh_file(std::string(KEYSCOPE_CMU_DIR) + "/" + name);
  EXPECT_TRUE(result.ok()) << (result.error ? result.error->to_string() : "");
  return result.ok() ? std::move(*result.clip) : Clip{};
}

class CmuForwardKinematics : public ::testing::TestWithParam<const char*> {};

// Only roots carry position channels in these files, so every bone keeps its offset's length
// in every frame: a wrong rotation order or a parent mix-up would not change that, but a
// broken matrix (scaling, shear, wrong parent transform) would.
TEST_P(CmuForwardKinematics, BoneLengthsStayConstantInEveryFrame) {
  const Clip clip = read_cmu(GetParam());
  ASSERT_GT(clip.frame_count, 0);
  const PositionMatrix positions = world_positions_all_frames(clip);
  ASSERT_EQ(positions.rows(), clip.frame_count);
  ASSERT_EQ(positions.cols(), 3 * static_cast<Eigen::Index>(clip.joints.size()));
  double largest_error = 0;
  for (std::size_t point = 0; point < clip.joints.size(); ++point) {
    const Joint& joint = clip.joints[point];
    if (joint.parent < 0) continue;
    const double length = joint.offset.norm();
    for (int frame = 0; frame < clip.frame_count; ++frame) {
      const Eigen::Vector3d here = positions.block<1, 3>(frame, 3 * static_cast<Eigen::Index>(point)).transpose();
      const Eigen::Vector3d parent = positions.block<1, 3>(frame, 3 * joint.parent).transpose();
      largest_error = std::max(largest_error, std::abs((here - parent).norm() - length));
    }
  }
  EXPECT_LT(largest_error, 1e-9);
}

TEST_P(CmuForwardKinematics, AllFramesAgreesWithOneFrameAndTheRootFollowsItsChannels) {
  const Clip clip = read_cmu(GetParam());
  const PositionMatrix positions = world_positions_all_frames(clip);
  for (int frame : {0, 1, clip.frame_count / 2, clip.frame_count - 1}) {
    const std::vector<Eigen::Vector3d> one = world_positions(clip, frame);
    for (std::size_t point = 0; point < one.size(); ++point)
      EXPECT_EQ((positions.block<1, 3>(frame, 3 * static_cast<Eigen::Index>(point))), one[point].transpose());
    // The root has Xposition Yposition Zposition first and a zero offset.
    EXPECT_EQ(one[0], Eigen::Vector3d(clip.value(frame, 0), clip.value(frame, 1), clip.value(frame, 2)));
    const std::vector<Eigen::Isometry3d> world = world_transforms(clip, frame);
    EXPECT_TRUE(world[5].linear().isUnitary(1e-12));
  }
}

// The all-frames path (a joint plan, no 4x4 transforms, frames split across threads) gives
// bit for bit what the one-frame path gives, on every frame and for any split.
TEST_P(CmuForwardKinematics, EveryFrameBitForBitAndTheSameOnAnyNumberOfThreads) {
  const Clip clip = read_cmu(GetParam());
  const PositionMatrix positions = world_positions_all_frames(clip);
  int frames_differing = 0;
  for (int frame = 0; frame < clip.frame_count; ++frame) {
    const std::vector<Eigen::Vector3d> one = world_positions(clip, frame);
    bool same = true;
    for (std::size_t point = 0; point < one.size(); ++point)
      same = same && positions.block<1, 3>(frame, 3 * static_cast<Eigen::Index>(point)) == one[point].transpose();
    frames_differing += same ? 0 : 1;
  }
  EXPECT_EQ(frames_differing, 0);
  for (int threads : {2, 3, 64}) {
    const PositionMatrix split = world_positions_all_frames(clip, threads);
    EXPECT_TRUE(split == positions) << threads << " threads";
  }
}

// The chosen frames of another channel matrix of the skeleton (here every other row of the
// clip's own, reversed in time, so no row is the clip's row at that index), on no pool and on
// pools of 1-3 threads: exactly world_positions_all_frames of that matrix in those rows, bit for
// bit; the other rows are left as they were.
TEST_P(CmuForwardKinematics, ChosenFramesOfAnyChannelMatrixBitForBitOnAnyPool) {
  const Clip clip = read_cmu(GetParam());
  ASSERT_GT(clip.frame_count, 100);
  Clip reversed = clip;
  for (int frame = 0; frame < clip.frame_count; ++frame) {
    const auto from = clip.frame(clip.frame_count - 1 - frame);
    std::copy(from.begin(), from.end(), reversed.frame(frame).begin());
  }
  const PositionMatrix expected = world_positions_all_frames(reversed);
  const base::ChannelMatrix values =
      Eigen::Map<const base::ChannelMatrix>(reversed.values.data(), clip.frame_count, clip.channel_count);
  std::vector<int> chosen;
  for (int frame = 1; frame < clip.frame_count; frame += 2) chosen.push_back(frame);
  base::WorkerPool one(1), two(2), three(3);
  for (base::WorkerPool* pool : {static_cast<base::WorkerPool*>(nullptr), &one, &two, &three}) {
    PositionMatrix positions = PositionMatrix::Constant(expected.rows(), expected.cols(), -7.0);
    world_positions_of_frames(clip, values, chosen, positions, pool);
    int wrong = 0;
    for (int frame = 0; frame < clip.frame_count; ++frame) {
      const bool is_chosen = frame % 2 == 1;
      const auto bytes = static_cast<std::size_t>(expected.cols()) * sizeof(double);
      if (is_chosen) {
        wrong += std::memcmp(positions.row(frame).data(), expected.row(frame).data(), bytes) != 0;
      } else {
        wrong += (positions.row(frame).array() != -7.0).any() ? 1 : 0;
      }
    }
    EXPECT_EQ(wrong, 0) << (pool != nullptr ? pool->threads() : 0) << " threads";
  }
  PositionMatrix too_small(clip.frame_count - 1, expected.cols());
  EXPECT_THROW(world_positions_of_frames(clip, values, chosen, too_small), std::invalid_argument);
  PositionMatrix positions(expected.rows(), expected.cols());
  const std::vector<int> outside{clip.frame_count};
  EXPECT_THROW(world_positions_of_frames(clip, values, outside, positions), std::invalid_argument);
  const base::ChannelMatrix narrow = values.leftCols(clip.channel_count - 1);
  EXPECT_THROW(world_positions_of_frames(clip, narrow, chosen, positions), std::invalid_argument);
}

// The linear reconstruction's positions by the angle-addition recurrence: within relative 1e-9
// (of the clip's extent) of forward kinematics on the reconstructed channel matrix, for key sets
// with short and long segments (up to the whole clip between two keys, where the recurrence runs
// longest); bit for bit the same on no pool and on pools of 1-3 threads; rows outside the given
// segments untouched; bad shapes, keys and segments refused.
TEST_P(CmuForwardKinematics, LinearReconstructionByRecurrenceWithinRoundingOfTheDirectPath) {
  const Clip clip = read_cmu(GetParam());
  ASSERT_GT(clip.frame_count, 1000);
  const base::ChannelMatrix original = clip.motion();
  const PositionMatrix clip_positions = world_positions_all_frames(clip);
  const double extent = clip_positions.cwiseAbs().maxCoeff();
  ASSERT_GT(extent, 0.0);
  const int n = clip.frame_count;
  std::vector<base::KeySet> key_sets{{0, n - 1}, {3, n / 2, n - 5}};
  base::KeySet every_25, irregular;
  for (int f = 0; f < n; f += 25) every_25.push_back(f);
  for (int f = 1, step = 1; f < n; f += step, step = step % 97 + 1) irregular.push_back(f);
  key_sets.push_back(every_25);
  key_sets.push_back(irregular);
  base::WorkerPool one(1), two(2), three(3);
  for (const base::KeySet& keys : key_sets) {
    SCOPED_TRACE(std::to_string(keys.size()) + " keys");
    const base::ChannelMatrix rebuilt = extract::reconstruct(base::MotionData{original, {}, 0.0}, keys);
    std::vector<int> inside, segments;
    for (std::size_t s = 0; s + 1 < keys.size(); ++s) {
      segments.push_back(static_cast<int>(s));
      for (int f = keys[s] + 1; f < keys[s + 1]; ++f) inside.push_back(f);
    }
    PositionMatrix direct = PositionMatrix::Zero(n, clip_positions.cols());
    world_positions_of_frames(clip, rebuilt, inside, direct);
    PositionMatrix alone = PositionMatrix::Constant(n, clip_positions.cols(), -7.0);
    linear_reconstruction_positions(clip, original, keys, segments, alone);
    double largest = 0.0;
    for (const int f : inside) largest = std::max(largest, (alone.row(f) - direct.row(f)).cwiseAbs().maxCoeff());
    EXPECT_LE(largest / extent, 1e-12);  // measured: 1.3e-15 .. 4e-15
    EXPECT_GT(largest, 0.0) << "no deviation at all: is the recurrence in use?";
    RecordProperty("largest_relative_deviation", std::to_string(largest / extent));
    int untouched = 0;
    for (const int key : keys) untouched += (alone.row(key).array() == -7.0).all() ? 1 : 0;
    EXPECT_EQ(untouched, static_cast<int>(keys.size()));
    for (base::WorkerPool* pool : {&one, &two, &three}) {
      PositionMatrix on_pool = PositionMatrix::Constant(n, clip_positions.cols(), -7.0);
      linear_reconstruction_positions(clip, original, keys, segments, on_pool, pool);
      EXPECT_EQ(std::memcmp(on_pool.data(), alone.data(), static_cast<std::size_t>(alone.size()) * sizeof(double)), 0)
          << pool->threads() << " threads";
    }
    // Only the segments asked for.
    PositionMatrix some = PositionMatrix::Constant(n, clip_positions.cols(), -7.0);
    const std::vector<int> second{1};
    if (keys.size() > 2) {
      linear_reconstruction_positions(clip, original, keys, second, some);
      for (int f = 0; f < n; ++f) {
        const bool in_second = f > keys[1] && f < keys[2];
        ASSERT_EQ(in_second ? 0 : 1, (some.row(f).array() == -7.0).all() ? 1 : 0) << "frame " << f;
        if (in_second) {
          ASSERT_EQ(std::memcmp(some.row(f).data(), alone.row(f).data(), static_cast<std::size_t>(some.cols()) * sizeof(double)), 0);
        }
      }
    }
  }
  PositionMatrix positions(n, clip_positions.cols());
  const base::KeySet keys{0, n - 1};
  const std::vector<int> first{0}, beyond{1};
  EXPECT_THROW(linear_reconstruction_positions(clip, original, keys, beyond, positions), std::invalid_argument);
  EXPECT_THROW(linear_reconstruction_positions(clip, original, {n - 1, 0}, first, positions), std::invalid_argument);
  EXPECT_THROW(linear_reconstruction_positions(clip, original, {0, n}, first, positions), std::invalid_argument);
  PositionMatrix too_small(n - 1, clip_positions.cols());
  EXPECT_THROW(linear_reconstruction_positions(clip, original, keys, first, too_small), std::invalid_argument);
  const base::ChannelMatrix narrow = original.leftCols(clip.channel_count - 1);
  EXPECT_THROW(linear_reconstruction_positions(clip, narrow, keys, first, positions), std::invalid_argument);
}

// Under either reading of the position channels (the rest pose is the OFFSETs').
TEST_P(CmuForwardKinematics, RestPoseIsTheSumOfOffsets) {
  const Clip clip = read_cmu(GetParam());
  const std::vector<Eigen::Vector3d> rest = rest_positions(clip);
  ASSERT_EQ(rest.size(), clip.joints.size());
  for (std::size_t point = 0; point < clip.joints.size(); ++point) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int joint = static_cast<int>(point); joint >= 0; joint = clip.joints[joint].parent) sum += clip.joints[joint].offset;
    EXPECT_LT((rest[point] - sum).norm(), 1e-12) << clip.joints[point].name;
  }
}

INSTANTIATE_TEST_SUITE_P(RealClips, CmuForwardKinematics, ::testing::Values("01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"),
                         testing::real_clip_test_name);

// A root at (1, 2, 3) with three rotation channels in the given order, and a child whose
// offset is (1, 2, 3); angles X = Y = Z = 90 degrees, so each of the six orders gives a
// different, exactly known child position.
Clip two_joint_clip(const std::string& order) {
  std::string channels;
  for (char axis : order) channels += std::string(" ") + axis + "rotation";
  const std::string text = "HIERARCHY\nROOT root\n{\n  OFFSET 1 2 3\n  CHANNELS 3" + channels +
                           "\n  JOINT child\n  {\n    OFFSET 1 2 3\n    CHANNELS 0\n  }\n}\n"
                           "MOTION\nFrames: 1\nFrame Time: 0.1\n90 90 90\n";
  return testing::read_ok(text);
}

struct OrderCase {
  const char* order;
  Eigen::Vector3d child;  // relative to the root, worked out by hand below
};

class RotationOrders : public ::testing::TestWithParam<OrderCase> {};

TEST_P(RotationOrders, KnownChildPosition) {
  const OrderCase& c = GetParam();
  const Clip clip = two_joint_clip(c.order);
  const std::vector<Eigen::Vector3d> positions = world_positions(clip, 0);
  EXPECT_LT((positions[0] - Eigen::Vector3d(1, 2, 3)).norm(), 1e-12);
  EXPECT_LT((positions[1] - (Eigen::Vector3d(1, 2, 3) + c.child)).norm(), 1e-12)
      << c.order << ": got " << (positions[1] - Eigen::Vector3d(1, 2, 3)).transpose();
}

// R = R(order[0]) R(order[1]) R(order[2]), so the last listed axis acts first on (1, 2, 3).
// At 90 degrees: Rx (x,y,z) -> (x,-z,y); Ry (x,y,z) -> (z,y,-x); Rz (x,y,z) -> (-y,x,z).
INSTANTIATE_TEST_SUITE_P(AllSix, RotationOrders,
                         ::testing::Values(OrderCase{"XYZ", {3, -2, 1}},    // Rz (-2,1,3)  Ry (3,1,2)   Rx (3,-2,1)
                                           OrderCase{"XZY", {-2, 1, 3}},    // Ry (3,2,-1)  Rz (-2,3,-1) Rx (-2,1,3)
                                           OrderCase{"YXZ", {1, -3, 2}},    // Rz (-2,1,3)  Rx (-2,-3,1) Ry (1,-3,2)
                                           OrderCase{"YZX", {2, 1, -3}},    // Rx (1,-3,2)  Rz (3,1,2)   Ry (2,1,-3)
                                           OrderCase{"ZXY", {-1, 3, 2}},    // Ry (3,2,-1)  Rx (3,1,2)   Rz (-1,3,2)
                                           OrderCase{"ZYX", {3, 2, -1}}),   // Rx (1,-3,2)  Ry (2,-3,-1) Rz (3,2,-1)
                         [](const ::testing::TestParamInfo<OrderCase>& order_case) { return std::string(order_case.param.order); });

// Against Eigen's own angle-axis composition, at angles that are not multiples of 90.
TEST(RotationOrdersGeneral, MatchEigenAngleAxisComposition) {
  const std::array<std::string, 6> orders{"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
  const Eigen::Vector3d degrees(30, -45, 110);  // X, Y, Z
  for (const std::string& order : orders) {
    std::string channels;
    for (char axis : order) channels += std::string(" ") + axis + "rotation";
    const std::string text = "HIERARCHY\nROOT root\n{\n  OFFSET 0 0 0\n  CHANNELS 3" + channels +
                             "\n  End Site\n  {\n    OFFSET 1 2 3\n  }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n" +
                             [&] {
                               std::string row;
                               for (char axis : order) row += std::to_string(degrees[axis - 'X']) + " ";
                               return row;
                             }() + "\n";
    const Clip clip = testing::read_ok(text);
    Eigen::Matrix3d expected = Eigen::Matrix3d::Identity();
    for (char axis : order)
      expected = expected * Eigen::AngleAxisd(degrees[axis - 'X'] * std::numbers::pi / 180, Eigen::Vector3d::Unit(axis - 'X')).toRotationMatrix();
    const std::vector<Eigen::Vector3d> positions = world_positions(clip, 0);
    EXPECT_LT((positions[1] - expected * Eigen::Vector3d(1, 2, 3)).norm(), 1e-12) << order;
    EXPECT_LT((local_rotation(clip.joints[0], clip.frame(0)) - expected).norm(), 1e-12) << order;
  }
}

// Position channels on any joint, each on an axis where the joint's OFFSET is 0: the two readings
// (replace that component, add to it) agree. Where they differ: test_position_channels.cpp.
TEST(ForwardKinematics, PositionChannelsOnAxesWhereOffsetIsZeroReadTheSameEitherWay) {
  Clip clip = testing::read_ok(
      "HIERARCHY\nROOT root\n{\n  OFFSET 10 0 0\n  CHANNELS 1 Yposition\n"
      "  JOINT slider\n  {\n    OFFSET 0 1 0\n    CHANNELS 2 Zposition Xrotation\n"
      "    End Site\n    {\n      OFFSET 0 1 0\n    }\n  }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.1\n5 3 90\n");
  for (const PositionChannels reading : {PositionChannels::Replace, PositionChannels::Add}) {
    clip.position_channels = reading;
    const std::vector<Eigen::Vector3d> positions = world_positions(clip, 0);
    EXPECT_LT((positions[0] - Eigen::Vector3d(10, 5, 0)).norm(), 1e-12);
    EXPECT_LT((positions[1] - Eigen::Vector3d(10, 6, 3)).norm(), 1e-12);
    // Rx(90) turns the end site's (0, 1, 0) into (0, 0, 1).
    EXPECT_LT((positions[2] - Eigen::Vector3d(10, 6, 4)).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace keyscope::motion
