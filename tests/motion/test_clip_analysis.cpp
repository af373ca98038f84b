// What clip_analysis guesses about a clip: the length unit.
#include <gtest/gtest.h>

#include <string>

#include "bvh_test_util.hpp"
#include "keyscope/motion/clip_analysis.hpp"

namespace keyscope::motion {
namespace {

using testing::read_cmu;

TEST(ClipAnalysis, UnitsGuessOnTheRealClips) {
  const UnitsGuess cmu = guess_units(read_cmu("01_01.bvh"));
  EXPECT_EQ(cmu.unit, LengthUnit::CmuUnits);
  EXPECT_NEAR(cmu.skeleton_height, 26.07, 0.01);  // the T-pose's arm span, in 1/0.45 inch
  EXPECT_NEAR(cmu.height_in_meters, 1.47, 0.01);
  const UnitsGuess boxing = guess_units(read_cmu("Boxing_Toes.bvh"));
  EXPECT_EQ(boxing.unit, LengthUnit::Centimeters);
  EXPECT_NEAR(boxing.height_in_meters, 1.73, 0.01);
}

TEST(ClipAnalysis, UnitsGuessOnScaledSkeletons) {
  const auto skeleton_of_height = [](double height) {
    return testing::read_ok("HIERARCHY\nROOT r\n{\n  OFFSET 0 0 0\n  CHANNELS 0\n  End Site\n  {\n    OFFSET 0 " +
                            std::to_string(height) + " 0\n  }\n}\nMOTION\nFrames: 0\nFrame Time: 0.1\n");
  };
  EXPECT_EQ(guess_units(skeleton_of_height(1.8)).unit, LengthUnit::Meters);
  EXPECT_EQ(guess_units(skeleton_of_height(180)).unit, LengthUnit::Centimeters);
  EXPECT_EQ(guess_units(skeleton_of_height(1750)).unit, LengthUnit::Millimeters);
  EXPECT_EQ(guess_units(skeleton_of_height(68)).unit, LengthUnit::Inches);
  EXPECT_EQ(guess_units(skeleton_of_height(30)).unit, LengthUnit::CmuUnits);
  EXPECT_DOUBLE_EQ(guess_units(skeleton_of_height(30)).skeleton_height, 30.0);
}

}  // namespace
}  // namespace keyscope::motion
