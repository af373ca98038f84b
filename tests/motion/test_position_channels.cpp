// Position channels on any joint under both readings (PositionChannels, clip.hpp): every forward
// kinematics path against an oracle composed from Eigen's own transforms, the CMU clips rewritten
// with other CHANNELS lines that describe the same motion, and the Bandai Namco clips (six
// channels on every joint, the channels holding the joints' translations) when they are there.
#include <gtest/gtest.h>

#include "../bandai_namco.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "bvh_test_util.hpp"
#include "channel_rewrite.hpp"
#include "keyscope/base/parallel.hpp"
#include "keyscope/motion/clip_analysis.hpp"
#include "keyscope/motion/forward_kinematics.hpp"

namespace keyscope::motion {
namespace {

constexpr std::array kBothReadings{PositionChannels::Replace, PositionChannels::Add};

std::string reading_name(PositionChannels reading) { return std::string(to_string(reading)); }

// "3.2e-15": small figures for RecordProperty (std::to_string would print 0.000000).
std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", value);
  return text;
}

// ---------------------------------------------------------------------------------------------
// The oracle: per joint Translation(t) * AngleAxis(c0) * AngleAxis(c1) * AngleAxis(c2), t being
// OFFSET with each position channel's component set to the channel's value (Replace) or added to
// it (Add); the world transform the parent's times that. Nothing of forward_kinematics.cpp.
std::vector<Eigen::Affine3d> oracle_transforms(const Clip& clip, std::span<const double> row, PositionChannels reading) {
  std::vector<Eigen::Affine3d> world(clip.joints.size());
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    const Joint& joint = clip.joints[j];
    Eigen::Vector3d translation = joint.offset;
    Eigen::Affine3d rotation = Eigen::Affine3d::Identity();
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
      const double value = row[static_cast<std::size_t>(joint.first_column) + c];
      const int axis = static_cast<int>(channel_axis(joint.channels[c]));
      if (is_position(joint.channels[c])) {
        translation[axis] = reading == PositionChannels::Replace ? value : translation[axis] + value;
      } else {
        rotation = rotation * Eigen::AngleAxisd(value * std::numbers::pi / 180.0, Eigen::Vector3d::Unit(axis));
      }
    }
    const Eigen::Affine3d local = Eigen::Translation3d(translation) * rotation;
    world[j] = joint.parent >= 0 ? world[static_cast<std::size_t>(joint.parent)] * local : local;
  }
  return world;
}

PositionMatrix oracle_positions(const Clip& clip, const base::ChannelMatrix& values, PositionChannels reading) {
  PositionMatrix positions(values.rows(), 3 * static_cast<Eigen::Index>(clip.joints.size()));
  for (Eigen::Index f = 0; f < values.rows(); ++f) {
    const std::vector<Eigen::Affine3d> world =
        oracle_transforms(clip, {values.row(f).data(), static_cast<std::size_t>(values.cols())}, reading);
    for (std::size_t j = 0; j < world.size(); ++j)
      positions.block<1, 3>(f, 3 * static_cast<Eigen::Index>(j)) = world[j].translation().transpose();
  }
  return positions;
}

// A chain of four joints under a rotated root, and a childless joint beside it. Position
// channels on joints whose OFFSET is not 0 on the channel's own axis (Root all three, Upper Y,
// Lower Z, Side X: there add and replace differ) and where it is 0 (Lower X); joints with one and
// two channels. 600 frames (two blocks for world_positions_all_frames' threads) of smooth values:
// angles up to 80 degrees, positions around 6 units from 0.
Clip oracle_chain() {
  std::string text =
      "HIERARCHY\n"
      "ROOT Root\n{\n  OFFSET 1 2 3\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
      "  JOINT Upper\n  {\n    OFFSET 0 10 0\n    CHANNELS 2 Yposition Xrotation\n"
      "    JOINT Middle\n    {\n      OFFSET 3 4 0\n      CHANNELS 1 Zrotation\n"
      "      JOINT Lower\n      {\n        OFFSET 0 5 2\n        CHANNELS 3 Zposition Xposition Yrotation\n"
      "        End Site\n        {\n          OFFSET 1 1 1\n        }\n      }\n    }\n  }\n"
      "  JOINT Side\n  {\n    OFFSET -4 0 1\n    CHANNELS 1 Xposition\n  }\n"
      "}\nMOTION\nFrames: 600\nFrame Time: 0.01\n";
  const std::vector<bool> is_position_column{true, true, true, false, false, false,  // Root
                                             true, false,                             // Upper
                                             false,                                   // Middle
                                             true, true, false,                       // Lower
                                             true};                                   // Side
  for (int f = 0; f < 600; ++f) {
    for (std::size_t c = 0; c < is_position_column.size(); ++c) {
      const double wave = std::sin(0.011 * f * static_cast<double>(c + 1) + static_cast<double>(c));
      const double value = is_position_column[c] ? 6.0 + 3.0 * wave : 80.0 * wave;
      if (c > 0) text += ' ';
      text += std::to_string(value);
    }
    text += "\n";
  }
  Clip clip = testing::read_ok(text);
  EXPECT_EQ(clip.channel_count, 13);
  return clip;
}

double largest_difference(const PositionMatrix& a, const PositionMatrix& b) { return (a - b).cwiseAbs().maxCoeff(); }

// One joint worked by hand: OFFSET (0, 10, 0) and a Yposition channel of 3 under an unrotated
// root. Replace: the joint is 3 above its parent; Add: 13. The axes without a channel keep OFFSET.
TEST(PositionChannels, KnownAnswerOnOneJoint) {
  Clip clip = testing::read_ok(
      "HIERARCHY\nROOT root\n{\n  OFFSET 0 0 0\n  CHANNELS 0\n"
      "  JOINT lifted\n  {\n    OFFSET 2 10 0\n    CHANNELS 1 Yposition\n"
      "    End Site\n    {\n      OFFSET 0 1 0\n    }\n  }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.1\n3\n");
  EXPECT_EQ(world_positions(clip, 0)[1], Eigen::Vector3d(2, 3, 0));
  EXPECT_EQ(world_positions(clip, 0)[2], Eigen::Vector3d(2, 4, 0));
  EXPECT_EQ(kept_offset(clip.joints[1], PositionChannels::Replace), Eigen::Vector3d(2, 0, 0));
  EXPECT_EQ(local_translation(clip.joints[1], clip.frame(0), PositionChannels::Replace), Eigen::Vector3d(2, 3, 0));
  clip.position_channels = PositionChannels::Add;
  EXPECT_EQ(world_positions(clip, 0)[1], Eigen::Vector3d(2, 13, 0));
  EXPECT_EQ(world_positions(clip, 0)[2], Eigen::Vector3d(2, 14, 0));
  EXPECT_EQ(kept_offset(clip.joints[1], PositionChannels::Add), Eigen::Vector3d(2, 10, 0));
}

// Every FK path on the chain against the oracle, under both readings: world_positions and
// world_transforms (one frame), world_positions_all_frames (1 and 3 threads),
// world_positions_of_frames (some frames of another matrix, on a pool) and
// linear_reconstruction_positions (the reconstruction between keys, against the oracle on a
// linear interpolation worked out here).
TEST(PositionChannelOracle, EveryForwardKinematicsPathUnderBothReadings) {
  Clip clip = oracle_chain();
  ASSERT_EQ(clip.frame_count, 600);
  const base::ChannelMatrix values = clip.motion();
  base::WorkerPool pool(2);
  for (const PositionChannels reading : kBothReadings) {
    SCOPED_TRACE(reading_name(reading));
    clip.position_channels = reading;
    const PositionMatrix expected = oracle_positions(clip, values, reading);
    const double extent = expected.cwiseAbs().maxCoeff();
    ASSERT_GT(extent, 10.0);
    const double tolerance = 1e-12 * extent;

    double one_frame = 0.0, rotations = 0.0;
    for (int f = 0; f < clip.frame_count; ++f) {
      const std::vector<Eigen::Vector3d> positions = world_positions(clip, f);
      const std::vector<Eigen::Isometry3d> transforms = world_transforms(clip, f);
      const std::vector<Eigen::Affine3d> oracle = oracle_transforms(clip, clip.frame(f), reading);
      ASSERT_EQ(positions.size(), clip.joints.size());
      for (std::size_t j = 0; j < positions.size(); ++j) {
        const Eigen::Vector3d want = expected.block<1, 3>(f, 3 * static_cast<Eigen::Index>(j)).transpose();
        one_frame = std::max({one_frame, (positions[j] - want).cwiseAbs().maxCoeff(),
                              (transforms[j].translation() - want).cwiseAbs().maxCoeff()});
        rotations = std::max(rotations, (transforms[j].linear() - oracle[j].linear()).cwiseAbs().maxCoeff());
      }
    }
    EXPECT_LE(one_frame, tolerance);
    EXPECT_LE(rotations, 1e-12);

    EXPECT_LE(largest_difference(world_positions_all_frames(clip, 1), expected), tolerance);
    EXPECT_LE(largest_difference(world_positions_all_frames(clip, 3), expected), tolerance);

    // Frames of another matrix (the clip's rows reversed in time) into the same rows.
    const base::ChannelMatrix reversed = values.colwise().reverse();
    const PositionMatrix expected_reversed = oracle_positions(clip, reversed, reading);
    std::vector<int> chosen;
    for (int f = 0; f < clip.frame_count; f += 3) chosen.push_back(f);
    PositionMatrix some = PositionMatrix::Zero(expected.rows(), expected.cols());
    world_positions_of_frames(clip, reversed, chosen, some, &pool);
    double of_frames = 0.0;
    for (const int f : chosen) of_frames = std::max(of_frames, (some.row(f) - expected_reversed.row(f)).cwiseAbs().maxCoeff());
    EXPECT_LE(of_frames, tolerance);

    // The linear reconstruction from keys, segments of 6, 142 and 448 frames inside.
    const base::KeySet keys{0, 7, 150, 599};
    base::ChannelMatrix rebuilt = values;
    for (std::size_t s = 0; s + 1 < keys.size(); ++s)
      for (int f = keys[s] + 1; f < keys[s + 1]; ++f) {
        const double t = static_cast<double>(f - keys[s]) / static_cast<double>(keys[s + 1] - keys[s]);
        rebuilt.row(f) = values.row(keys[s]) + t * (values.row(keys[s + 1]) - values.row(keys[s]));
      }
    const PositionMatrix expected_rebuilt = oracle_positions(clip, rebuilt, reading);
    PositionMatrix reconstruction = PositionMatrix::Zero(expected.rows(), expected.cols());
    const std::vector<int> segments{0, 1, 2};
    linear_reconstruction_positions(clip, values, keys, segments, reconstruction, &pool);
    double reconstructed = 0.0;
    for (std::size_t s = 0; s + 1 < keys.size(); ++s)
      for (int f = keys[s] + 1; f < keys[s + 1]; ++f)
        reconstructed = std::max(reconstructed, (reconstruction.row(f) - expected_rebuilt.row(f)).cwiseAbs().maxCoeff());
    EXPECT_LE(reconstructed, 1e-9 * extent);  // the recurrence's rounding; measured ~1e-14 of the extent
    RecordProperty("reconstruction_deviation_" + reading_name(reading), scientific(reconstructed / extent));
  }
}

// The two readings pose the chain differently, by exactly what they disagree on: the root by its
// OFFSET (1, 2, 3) (Add: OFFSET + channels, Replace: the channels), the joints below by more.
TEST(PositionChannelOracle, ReplaceAndAddDifferOnTheChain) {
  Clip clip = oracle_chain();
  clip.position_channels = PositionChannels::Replace;
  const PositionMatrix replace = world_positions_all_frames(clip);
  clip.position_channels = PositionChannels::Add;
  const PositionMatrix add = world_positions_all_frames(clip);
  for (int f = 0; f < clip.frame_count; f += 50) {
    const Eigen::Vector3d root = (add.block<1, 3>(f, 0) - replace.block<1, 3>(f, 0)).transpose();
    EXPECT_LT((root - Eigen::Vector3d(1, 2, 3)).norm(), 1e-12) << "frame " << f;
    for (const char* name : {"Upper", "Lower", "Side"}) {
      const auto j = static_cast<Eigen::Index>(clip.find_joint(name));
      EXPECT_GT((add.block<1, 3>(f, 3 * j) - replace.block<1, 3>(f, 3 * j)).norm(), 1.0) << name << " frame " << f;
    }
  }
  const PositionChannelUse use = position_channel_use(clip);
  EXPECT_EQ(use.joints_with_position_channels, 4);
  EXPECT_EQ(use.joints_where_readings_differ, 4);
  EXPECT_TRUE(use.readings_differ());
}

// The rest pose is the OFFSETs' skeleton under both readings (not the all-zero channels, which
// under Replace would put Upper on its parent).
TEST(PositionChannelOracle, RestPoseIsTheOffsetsUnderBothReadings) {
  Clip clip = oracle_chain();
  for (const PositionChannels reading : kBothReadings) {
    clip.position_channels = reading;
    const std::vector<Eigen::Vector3d> rest = rest_positions(clip);
    EXPECT_EQ(rest[1], Eigen::Vector3d(1, 12, 3)) << reading_name(reading);
    EXPECT_EQ(rest[4], Eigen::Vector3d(5, 22, 6)) << reading_name(reading);  // End Site: 1+0+3+0+1, 2+10+4+5+1, 3+0+0+2+1
  }
}

// ---------------------------------------------------------------------------------------------
// The CMU clips rewritten.

Clip read_cmu(const std::string& name) {
  BvhReadResult result = read_bvh_file(std::string(KEYSCOPE_CMU_DIR) + "/" + name);
  EXPECT_TRUE(result.ok()) << (result.error ? result.error->to_string() : "");
  return result.ok() ? std::move(*result.clip) : Clip{};
}

struct OrderCase {
  const char* clip;
  const char* order;
};

class CmuInAnotherRotationOrder : public ::testing::TestWithParam<OrderCase> {};

// Each joint's rotation converted exactly (as a matrix) to the Euler angles of another order and
// the CHANNELS lines rewritten: read back, every frame's world positions are the original's.
TEST_P(CmuInAnotherRotationOrder, SameWorldPositionsInEveryFrame) {
  const Clip clip = read_cmu(GetParam().clip);
  ASSERT_GT(clip.frame_count, 0);
  const std::string order = GetParam().order;
  const Clip rewritten = testing::with_rotation_order(clip, order);
  ASSERT_EQ(rewritten.frame_count, clip.frame_count);
  // The rewrite is real: the rotation channels of a joint now read in the new order, with other angles.
  const Joint& joint = rewritten.joints[1];
  std::string read_order;
  for (const ChannelType type : joint.channels)
    if (is_rotation(type)) read_order += "XYZ"[static_cast<int>(channel_axis(type))];
  EXPECT_EQ(read_order, order);
  EXPECT_NE(rewritten.values, clip.values);
  const PositionMatrix original = world_positions_all_frames(clip);
  const PositionMatrix positions = world_positions_all_frames(rewritten);
  const double extent = original.cwiseAbs().maxCoeff();
  const double deviation = largest_difference(positions, original);
  EXPECT_LE(deviation, 1e-9 * extent);
  RecordProperty("relative_deviation", scientific(deviation / extent));
}

INSTANTIATE_TEST_SUITE_P(RealClips, CmuInAnotherRotationOrder,
                         ::testing::Values(OrderCase{"01_01.bvh", "XYZ"}, OrderCase{"01_01.bvh", "YXZ"},
                                           OrderCase{"01_03.bvh", "XYZ"}, OrderCase{"Boxing_Toes.bvh", "YXZ"}),
                         [](const ::testing::TestParamInfo<OrderCase>& order_case) {
                           const std::string file = order_case.param.clip;
                           std::string name = file.substr(0, file.find('.'));
                           std::erase(name, '_');
                           return (std::isdigit(static_cast<unsigned char>(name[0])) ? "Clip" + name : name) + "To" +
                                  order_case.param.order;
                         });

class CmuWithSixChannelsEverywhere : public ::testing::TestWithParam<const char*> {};

// Position channels holding the OFFSETs on every joint (the Bandai Namco layout): read back with
// the default reading, the same world positions in every frame, bit for bit, through the
// all-frames path and the reconstruction's; the same rest pose and units. Under Add the same file
// doubles every bone with position channels (each joint's translation is OFFSET + OFFSET).
TEST_P(CmuWithSixChannelsEverywhere, ReplaceGivesTheOriginalAndAddDoublesTheBones) {
  const Clip clip = read_cmu(GetParam());
  Clip six = testing::with_position_channels_everywhere(clip);
  ASSERT_EQ(six.frame_count, clip.frame_count);
  EXPECT_EQ(six.channel_count, 6 * clip.joint_count());
  EXPECT_EQ(six.position_channels, PositionChannels::Replace);
  EXPECT_EQ(position_channel_use(six).joints_with_position_channels, clip.joint_count());
  EXPECT_TRUE(position_channel_use(six).readings_differ());
  EXPECT_FALSE(position_channel_use(clip).readings_differ());

  const PositionMatrix original = world_positions_all_frames(clip);
  EXPECT_TRUE(world_positions_all_frames(six) == original);
  EXPECT_EQ(rest_positions(six), rest_positions(clip));
  EXPECT_EQ(guess_units(six).unit, guess_units(clip).unit);
  const base::KeySet keys{0, clip.frame_count / 3, clip.frame_count - 1};
  const std::vector<int> segments{0, 1};
  PositionMatrix from_six = original, from_clip = original;
  linear_reconstruction_positions(six, six.motion(), keys, segments, from_six);
  linear_reconstruction_positions(clip, clip.motion(), keys, segments, from_clip);
  EXPECT_TRUE(from_six == from_clip);

  six.position_channels = PositionChannels::Add;
  const PositionMatrix doubled = world_positions_all_frames(six);
  double worst_ratio_error = 0.0;
  int bones = 0;
  for (std::size_t j = 0; j < six.joints.size(); ++j) {
    const Joint& joint = six.joints[j];
    // Bones whose child has position channels and whose parent is not the root (the root's
    // channels were the clip's own: its position moves, its OFFSET is 0).
    if (joint.is_end_site || joint.parent <= 0 || joint.offset.norm() == 0.0) continue;
    ++bones;
    for (int f = 0; f < six.frame_count; f += 7) {
      const double length = (doubled.block<1, 3>(f, 3 * static_cast<Eigen::Index>(j)) -
                             doubled.block<1, 3>(f, 3 * static_cast<Eigen::Index>(joint.parent)))
                                .norm();
      worst_ratio_error = std::max(worst_ratio_error, std::abs(length / joint.offset.norm() - 2.0));
    }
  }
  EXPECT_GT(bones, 15);
  EXPECT_LT(worst_ratio_error, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(RealClips, CmuWithSixChannelsEverywhere, ::testing::Values("01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"),
                         testing::real_clip_test_name);

// ---------------------------------------------------------------------------------------------
// The Bandai Namco clips (CC BY-NC: read where they are, never copied into the repository).

using keyscope::test::bandai_namco_clips;

// The largest range over the frames of a joint's position channels.
double position_channel_range(const Clip& clip, const Joint& joint) {
  double range = 0.0;
  for (std::size_t c = 0; c < joint.channels.size(); ++c) {
    if (!is_position(joint.channels[c])) continue;
    double low = clip.value(0, joint.first_column + static_cast<int>(c)), high = low;
    for (int f = 1; f < clip.frame_count; ++f) {
      const double v = clip.value(f, joint.first_column + static_cast<int>(c));
      low = std::min(low, v);
      high = std::max(high, v);
    }
    range = std::max(range, high - low);
  }
  return range;
}

struct BoneCheck {
  double worst_length_error = 0.0;   // | bone length - |OFFSET| |, file units, over bones and frames
  double smallest_ratio = 1e300;     // bone length / |OFFSET|
  double largest_ratio = 0.0;
  std::vector<std::string> moving;   // joints skipped: position channels that carry motion
  double tallest_m = 0.0, shortest_m = 1e300;  // vertical extent of a frame, metres by the units guess
};

// Every bone (a point to its parent, world positions by FK) in every frame against its rest
// length |OFFSET|. The rule for the bone left out: a joint whose position channels vary by more
// than 1 file unit over the clip carries motion in them (Hips, below the static joint_Root), so
// its distance to the parent is not a bone; every other joint's channels stay within 1e-5 of
// its OFFSET in these files.
BoneCheck check_bones(const Clip& clip) {
  BoneCheck check;
  const PositionMatrix positions = world_positions_all_frames(clip);
  const double metres = meters_per_unit(guess_units(clip).unit);
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    const Joint& joint = clip.joints[j];
    if (joint.parent < 0 || joint.offset.norm() == 0.0) continue;
    if (position_channel_range(clip, joint) > 1.0) {
      check.moving.push_back(joint.name);
      continue;
    }
    for (int f = 0; f < clip.frame_count; ++f) {
      const double length = (positions.block<1, 3>(f, 3 * static_cast<Eigen::Index>(j)) -
                             positions.block<1, 3>(f, 3 * static_cast<Eigen::Index>(joint.parent)))
                                .norm();
      check.worst_length_error = std::max(check.worst_length_error, std::abs(length - joint.offset.norm()));
      check.smallest_ratio = std::min(check.smallest_ratio, length / joint.offset.norm());
      check.largest_ratio = std::max(check.largest_ratio, length / joint.offset.norm());
    }
  }
  for (int f = 0; f < clip.frame_count; ++f) {
    double low = 1e300, high = -1e300;
    for (std::size_t j = 0; j < clip.joints.size(); ++j) {
      low = std::min(low, positions(f, 3 * static_cast<Eigen::Index>(j) + 1));  // Y is up in these files
      high = std::max(high, positions(f, 3 * static_cast<Eigen::Index>(j) + 1));
    }
    check.tallest_m = std::max(check.tallest_m, (high - low) * metres);
    check.shortest_m = std::min(check.shortest_m, (high - low) * metres);
  }
  return check;
}

// The default reading keeps every bone at its rest length in every frame, and the figure is a
// person's height (1 to 2.2 m: standing, walking, running, hands raised); the add reading
// doubles the bones (the figure above 2.2 m), which is why the default is replace.
TEST(BandaiNamcoCorpus, BonesKeepTheirOffsetLengthUnderReplaceAndDoubleUnderAdd) {
  const std::vector<std::filesystem::path> clips = bandai_namco_clips();
  SKIP_WITHOUT_BANDAI_NAMCO(clips);
  EXPECT_GE(clips.size(), 12u);
  for (const std::filesystem::path& path : clips) {
    SCOPED_TRACE(path.filename().string());
    BvhReadResult read = read_bvh_file(path);
    ASSERT_TRUE(read.ok()) << read.error->to_string();
    Clip& clip = *read.clip;
    EXPECT_EQ(clip.position_channels, PositionChannels::Replace);
    EXPECT_EQ(position_channel_use(clip).joints_with_position_channels, clip.joint_count());
    EXPECT_TRUE(position_channel_use(clip).readings_differ());

    const BoneCheck replace = check_bones(clip);
    EXPECT_EQ(replace.moving, std::vector<std::string>{"Hips"});
    // Measured 2.3e-10: the channels differ from OFFSET (by up to 9e-6) only across the bone.
    EXPECT_LT(replace.worst_length_error, 1e-6);
    EXPECT_GE(replace.shortest_m, 1.0);
    EXPECT_LE(replace.tallest_m, 2.2);
    RecordProperty(path.stem().string() + "_replace_worst_bone_error", scientific(replace.worst_length_error));
    RecordProperty(path.stem().string() + "_replace_height_m",
                   std::to_string(replace.shortest_m) + ".." + std::to_string(replace.tallest_m));

    clip.position_channels = PositionChannels::Add;
    const BoneCheck add = check_bones(clip);
    EXPECT_GT(add.smallest_ratio, 1.999);
    EXPECT_LT(add.largest_ratio, 2.001);
    EXPECT_GT(add.shortest_m, 2.2);
    RecordProperty(path.stem().string() + "_add_height_m",
                   std::to_string(add.shortest_m) + ".." + std::to_string(add.tallest_m));
  }
}

}  // namespace
}  // namespace keyscope::motion
