#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "keyscope/extract/isodata.hpp"
#include "keyscope/extract/settings.hpp"
#include "synthetic.hpp"

namespace ke = keyscope::extract;

TEST(Settings, ValidateSaysWhatIsWrong) {
  ke::Settings settings;
  EXPECT_TRUE(settings.validate().empty());
  settings.frames_per_cluster = -3;
  settings.max_merges_per_iteration = -1;
  const auto problems = settings.validate();
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("frames_per_cluster"), std::string::npos);
  EXPECT_NE(problems[0].find("-3"), std::string::npos);
  EXPECT_NE(problems[1].find("max_merges_per_iteration"), std::string::npos);
  EXPECT_THROW(ke::extract_isodata(ke::synthetic::pose_clip(2, 30, 5).motion, settings), std::invalid_argument);
}
