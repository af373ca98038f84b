#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "keyscope/extract/isodata.hpp"
#include "keyscope/extract/settings.hpp"
#include "synthetic.hpp"
#include "words_round_trip.hpp"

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

TEST(Settings, EveryEnumsWordsParseBackToTheirValues) {
  using ke::testing::expect_words_round_trip;
  expect_words_round_trip({ke::WeightScheme::Hierarchy, ke::WeightScheme::Equal, ke::WeightScheme::Custom});
  expect_words_round_trip({ke::AngleDifference::Wrapped, ke::AngleDifference::Raw});
  expect_words_round_trip({ke::FrameMetric::Euler, ke::FrameMetric::Rotation});
  expect_words_round_trip({ke::Dispersion::Within, ke::Dispersion::Variance, ke::Dispersion::Printed});
  expect_words_round_trip({ke::InitialClasses::CentreScan, ke::InitialClasses::AdjacentCut});
  expect_words_round_trip({ke::ClusterSpace::Runs, ke::ClusterSpace::Pose});
  expect_words_round_trip({ke::RateScaling::PerSecond, ke::RateScaling::PerFrame});
  expect_words_round_trip({ke::ThresholdUpdate::Static, ke::ThresholdUpdate::Dynamic});
}

// The words the CLI's flags and the JSON's settings fields have always had (the first of each the
// default), so that moving them into the library changed neither.
TEST(Settings, WordsAreTheFlagsWords) {
  const ke::Settings defaults;
  EXPECT_EQ(ke::to_string(defaults.weights), "hierarchy");
  EXPECT_EQ(ke::to_string(ke::WeightScheme::Custom), "custom");
  EXPECT_EQ(ke::to_string(defaults.angle_difference), "wrapped");
  EXPECT_EQ(ke::to_string(defaults.distance), "euler");
  EXPECT_EQ(ke::to_string(defaults.dispersion), "within");
  EXPECT_EQ(ke::to_string(ke::Dispersion::Printed), "printed");
  EXPECT_EQ(ke::to_string(defaults.initial_classes), "centre");
  EXPECT_EQ(ke::to_string(ke::InitialClasses::AdjacentCut), "adjacent");
  EXPECT_EQ(ke::to_string(defaults.cluster_space), "runs");
  EXPECT_EQ(ke::to_string(defaults.rate_scaling), "per-second");
  EXPECT_EQ(ke::to_string(ke::RateScaling::PerFrame), "per-frame");
  EXPECT_EQ(ke::to_string(defaults.threshold_update), "static");
}
