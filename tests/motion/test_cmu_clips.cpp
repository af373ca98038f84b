// The reader on the three real clips of Debian's assimp-testmodels. They must be there: a
// missing file is a failure (the set-up is broken), not a skip.
#include <gtest/gtest.h>

#include <string>

#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/clip_analysis.hpp"

namespace keyscope::motion {
namespace {

Clip read_cmu(const std::string& name, std::size_t expected_warnings = 0) {
  BvhReadResult result = read_bvh_file(std::string(KEYSCOPE_CMU_DIR) + "/" + name);
  if (!result.ok()) {
    ADD_FAILURE() << result.error->to_string();
    return {};
  }
  EXPECT_EQ(result.warnings.size(), expected_warnings);
  return std::move(*result.clip);
}

std::string channel_names(const Joint& joint) {
  std::string names;
  for (ChannelType type : joint.channels) names += std::string(channel_type_name(type)) + " ";
  return names;
}

TEST(CmuClips, Clip01_01Counts) {
  const Clip clip = read_cmu("01_01.bvh");
  EXPECT_EQ(clip.frame_count, 2752);
  EXPECT_EQ(clip.joint_count(), 31);
  EXPECT_EQ(clip.end_site_count(), 7);
  EXPECT_EQ(clip.channel_count, 96);
  EXPECT_DOUBLE_EQ(clip.frame_time, 0.0083333);
  EXPECT_EQ(clip.roots().size(), 1u);
  EXPECT_EQ(clip.joints[0].name, "Hips");
  EXPECT_EQ(channel_names(clip.joints[0]), "Xposition Yposition Zposition Zrotation Yrotation Xrotation ");
  for (const Joint& joint : clip.joints)
    if (!joint.is_end_site && joint.parent >= 0) {
      EXPECT_EQ(channel_names(joint), "Zrotation Yrotation Xrotation ") << joint.name;
    }
  // First row: "9.3722 17.8693 -17.3198 0 0 0 0 0 0 -17 0 ..."
  EXPECT_DOUBLE_EQ(clip.value(0, 0), 9.3722);
  EXPECT_DOUBLE_EQ(clip.value(0, 1), 17.8693);
  EXPECT_DOUBLE_EQ(clip.value(0, 2), -17.3198);
  EXPECT_DOUBLE_EQ(clip.value(0, 9), -17.0);
}

TEST(CmuClips, Clip01_03Counts) {
  const Clip clip = read_cmu("01_03.bvh");
  EXPECT_EQ(clip.frame_count, 4511);
  EXPECT_EQ(clip.joint_count(), 31);
  EXPECT_EQ(clip.end_site_count(), 7);
  EXPECT_EQ(clip.channel_count, 96);
  EXPECT_DOUBLE_EQ(clip.frame_time, 0.0083333);
  EXPECT_DOUBLE_EQ(clip.value(0, 0), -0.8085);
  EXPECT_DOUBLE_EQ(clip.value(0, 1), 17.8049);
  EXPECT_DOUBLE_EQ(clip.value(0, 2), 18.3516);
}

TEST(CmuClips, BoxingToesCounts) {
  // The file holds one row more than its "Frames: 3069": a warning, and the header wins.
  BvhReadResult result = read_bvh_file(std::string(KEYSCOPE_CMU_DIR) + "/Boxing_Toes.bvh");
  ASSERT_TRUE(result.ok()) << result.error->to_string();
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_EQ(result.warnings[0].code, BvhWarningCode::ExtraFrames);
  EXPECT_EQ(result.warnings[0].line, 3199);
  const Clip& clip = *result.clip;
  EXPECT_EQ(clip.frame_count, 3069);
  EXPECT_EQ(clip.joint_count(), 21);
  EXPECT_EQ(clip.end_site_count(), 5);
  EXPECT_EQ(clip.channel_count, 66);
  EXPECT_DOUBLE_EQ(clip.frame_time, 0.01);
  EXPECT_EQ(clip.joints[0].name, "Hips");
  EXPECT_EQ(channel_names(clip.joints[0]), "Xposition Yposition Zposition Zrotation Xrotation Yrotation ");
  for (const Joint& joint : clip.joints)
    if (!joint.is_end_site && joint.parent >= 0) {
      EXPECT_EQ(channel_names(joint), "Zrotation Xrotation Yrotation ") << joint.name;
    }
  // First row: "-6.101614 91.753342 50.165031 1.327254 -1.993820 179.842245 ..."
  EXPECT_DOUBLE_EQ(clip.value(0, 0), -6.101614);
  EXPECT_DOUBLE_EQ(clip.value(0, 1), 91.753342);
  EXPECT_DOUBLE_EQ(clip.value(0, 5), 179.842245);
}

}  // namespace
}  // namespace keyscope::motion
