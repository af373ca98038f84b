// The key-frame library's checks on a whole clip (app/analysis/clip_checks): the cgspeed T-pose
// frame, the Euler filter in place, marker glitches.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analysis/clip_checks.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/clip_analysis.hpp"
#include "keyscope/motion/forward_kinematics.hpp"

namespace keyscope::analysis {
namespace {

motion::Clip read_cmu(const std::string& name) {
  motion::BvhReadResult read = motion::read_bvh_file(std::string(KEYSCOPE_CMU_DIR) + "/" + name);
  if (!read.ok()) {
    ADD_FAILURE() << read.error->to_string();
    return {};
  }
  return std::move(*read.clip);
}

TEST(ClipChecks, CgspeedTPoseFrame) {
  EXPECT_TRUE(first_frame_is_tpose(read_cmu("01_01.bvh")));
  EXPECT_TRUE(first_frame_is_tpose(read_cmu("01_03.bvh")));
  EXPECT_FALSE(first_frame_is_tpose(read_cmu("Boxing_Toes.bvh")));
  // The same clip without its first frame has no T-pose.
  motion::Clip clip = read_cmu("01_01.bvh");
  clip.values.erase(clip.values.begin(), clip.values.begin() + clip.channel_count);
  --clip.frame_count;
  EXPECT_FALSE(first_frame_is_tpose(clip));
}

TEST(ClipChecks, EulerFilterInPlaceKeepsThePosesAndRecordsItsReport) {
  const motion::Clip file = read_cmu("01_03.bvh");
  motion::Clip filtered = file;
  const base::AngleContinuity report = make_angles_continuous(filtered);
  EXPECT_GT(report.wraps + report.flips, 0);  // 01_03 has both
  ASSERT_TRUE(filtered.angle_filter.has_value());
  EXPECT_EQ(filtered.angle_filter->wraps, report.wraps);
  EXPECT_EQ(filtered.angle_filter->flips, report.flips);
  EXPECT_NE(filtered.values, file.values);
  // The numbers moved, the poses did not.
  for (int frame = 0; frame < file.frame_count; frame += 97) {
    const auto before = motion::world_positions(file, frame);
    const auto after = motion::world_positions(filtered, frame);
    ASSERT_EQ(before.size(), after.size());
    for (std::size_t p = 0; p < before.size(); ++p) EXPECT_LT((before[p] - after[p]).norm(), 1e-6) << frame;
  }
  // Continuous: no channel steps by more than 180 degrees from one frame to the next.
  for (int frame = 1; frame < filtered.frame_count; ++frame)
    for (int c = 0; c < filtered.channel_count; ++c)
      ASSERT_LE(std::abs(filtered.value(frame, c) - filtered.value(frame - 1, c)), 180.0) << frame << " " << c;
}

TEST(ClipChecks, GlitchesIndexTheMotionJoints) {
  // A clean clip has none; a one-frame spike on one joint is found on that joint.
  motion::Clip clip = read_cmu("01_01.bvh");
  EXPECT_TRUE(find_glitches(clip).empty());
  const int motion_joint = 5;
  const int joint = motion::joint_index_of_motion_joint(clip, motion_joint);
  ASSERT_GE(joint, 0);
  const int column = clip.joints[joint].first_column;
  const int frame = clip.frame_count / 2;
  clip.values[static_cast<std::size_t>(frame) * clip.channel_count + column] += 90.0;
  const std::vector<extract::Glitch> glitches = find_glitches(clip);
  ASSERT_FALSE(glitches.empty());
  bool found = false;
  for (const extract::Glitch& glitch : glitches) found = found || glitch.joint == motion_joint;
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace keyscope::analysis
