// The paper's Picture 1 on real motion capture: Eq. 2's curve (delta_1^2 + delta_2^2 against T,
// Dif in descending order) has its lowest point inside the curve, not at either end, and that
// point is the threshold T, D_T the T-th largest step ("the abscissa of lowest point in the
// curve is 36 ... D_36 is the required threshold"; 35 steps above it, so 37 initial classes).
// The curve is recomputed here from the result's Dif, with its own sums.
//
// On the three CMU clips of Debian's assimp-testmodels (they fail, not skip, when missing), and
// on the Bandai Namco clips when ../shared/corpus/bandai-namco is there (CC BY-NC, never in the
// repository: skipped with a message otherwise). Under the readings whose figures have an inner
// minimum (docs/paper-readings.md): the default within-class dispersion, with the adjacent cut
// of the initial classes, equal weights and the rotation reading of Eq. 1. The two literal
// readings of Eq. 2 (`--dispersion variance|printed`) put T at 1 on these clips (a class of one
// step has no dispersion): Picture 1's shape is not theirs to reproduce.
#include <gtest/gtest.h>

#include "../bandai_namco.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "keyscope/extract/glitches.hpp"
#include "keyscope/extract/isodata.hpp"
#include "keyscope/extract/tpose.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "analysis/clip_checks.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

struct Reading {
  const char* name;
  ke::Settings settings;
};

std::vector<Reading> readings() {
  std::vector<Reading> out(4);
  out[0].name = "defaults";
  out[1].name = "adjacent cut";
  out[1].settings.initial_classes = ke::InitialClasses::AdjacentCut;
  out[2].name = "equal weights";
  out[2].settings.weights = ke::WeightScheme::Equal;
  out[3].name = "rotation distance";
  out[3].settings.distance = ke::FrameMetric::Rotation;
  return out;
}

// Eq. 2 under the within-class reading, recomputed: class 1 the T largest values, class 2 the
// rest, each class's sum of squared deviations from its mean (two passes per class: no prefix
// sums, so it shares nothing with the library's O(1)-per-T sums but the definition).
std::vector<double> eq2_within_curve(std::vector<double> values) {
  std::sort(values.begin(), values.end(), std::greater<>());
  const auto ssd = [&](std::size_t begin, std::size_t end) {
    long double mean = 0;
    for (std::size_t i = begin; i < end; ++i) mean += values[i];
    mean /= static_cast<long double>(end - begin);
    long double sum = 0;
    for (std::size_t i = begin; i < end; ++i) sum += (values[i] - mean) * (values[i] - mean);
    return static_cast<double>(sum);
  };
  std::vector<double> curve;  // O(M^2) for M steps: a few thousand on these clips
  for (std::size_t T = 1; T < values.size(); ++T) curve.push_back(ssd(0, T) + ssd(T, values.size()));
  return curve;
}

// Picture 1's property on one clip under one reading.
void expect_picture_1(const kb::MotionData& motion, const std::vector<ke::Glitch>& glitches, const Reading& reading,
                      const std::string& clip) {
  ke::Settings settings = reading.settings;
  settings.skip_leading_frames = ke::leading_frames_to_skip(motion, ke::LeadingTPose::Auto);  // --tpose auto
  settings.bridged_glitches = glitches;                                                      // --glitches auto
  const ke::ExtractionResult result = ke::extract_isodata(motion, settings);
  const std::string where = clip + " (" + reading.name + ")";
  // Eq. 2 sees the steps after the skipped T-pose frames.
  const std::vector<double> steps(result.dif.begin() + settings.skip_leading_frames, result.dif.end());
  const std::vector<double>& curve = result.threshold.curve;
  ASSERT_GT(steps.size(), 20u) << where;
  ASSERT_EQ(curve.size(), steps.size() - 1) << where;
  const std::vector<double> recomputed = eq2_within_curve(steps);
  const double scale = *std::max_element(recomputed.begin(), recomputed.end());
  double worst = 0;
  for (std::size_t i = 0; i < curve.size(); ++i) worst = std::max(worst, std::abs(curve[i] - recomputed[i]));
  EXPECT_LE(worst, 1e-9 * scale) << where << ": the library's Eq. 2 curve is not the recomputed one";

  // The lowest point (the first, as the library breaks ties) is T, inside the curve.
  const int T = result.threshold.T;
  const auto lowest = std::min_element(recomputed.begin(), recomputed.end());
  EXPECT_EQ(T, static_cast<int>(lowest - recomputed.begin()) + 1) << where;
  EXPECT_GT(T, 1) << where << ": the minimum at the curve's first point";
  EXPECT_LT(T, static_cast<int>(curve.size())) << where << ": the minimum at the curve's last point";
  // ... below both ends by a margin: a curve that falls to one end and is flat there would pass
  // the index test with a minimum that is not Picture 1's dip.
  EXPECT_LT(*lowest, recomputed.front() * 0.99) << where;
  EXPECT_LT(*lowest, recomputed.back() * 0.99) << where;

  // D_T is the T-th largest step, and the step of the frame pair Eq. 4 and 5 use.
  std::vector<double> sorted = steps;
  std::sort(sorted.begin(), sorted.end(), std::greater<>());
  EXPECT_EQ(result.threshold.D_T, sorted[static_cast<std::size_t>(T - 1)]) << where;
  ASSERT_GE(result.threshold.pair_frame, 0) << where;
  EXPECT_EQ(result.dif[static_cast<std::size_t>(result.threshold.pair_frame)], result.threshold.D_T) << where;
  // The adjacent cut counts Picture 1's initial classes: one more than the steps at or above
  // D_T ("35 elements greater than D_36, so the number of initial classes is 37").
  if (settings.initial_classes == ke::InitialClasses::AdjacentCut) {
    const auto at_least = std::count_if(steps.begin(), steps.end(), [&](double d) { return d >= result.threshold.D_T; });
    EXPECT_EQ(result.initial_class_count, static_cast<int>(at_least) + 1) << where;
  }
}

// A clip as the commands read it under their defaults (app/extract_support.cpp's prepare_clip):
// the Euler filter right after reading, then the motion with its marker glitches bridged. The
// figures of docs/paper-readings.md are of this reading; on the file's own numbers two Bandai
// Namco walk-turn clips put T at 1 (a gimbal-lock swing of Euler triples as the largest step).
struct Prepared {
  kb::MotionData motion;
  std::vector<ke::Glitch> glitches;
};

Prepared read_as_the_commands_do(const std::filesystem::path& path) {
  auto read = keyscope::motion::read_bvh_file(path.string());
  if (!read.ok()) {
    ADD_FAILURE() << path << ": " << read.error->to_string();
    return {};
  }
  keyscope::analysis::make_angles_continuous(*read.clip);
  Prepared prepared{keyscope::motion::to_motion_data(*read.clip), {}};
  prepared.glitches = ke::find_glitches(prepared.motion);
  return prepared;
}

class Picture1OnCmu : public ::testing::TestWithParam<const char*> {};

TEST_P(Picture1OnCmu, TheThresholdIsTheInnerMinimumOfEq2sCurve) {
  const Prepared clip = read_as_the_commands_do(std::filesystem::path(KEYSCOPE_CMU_DIR) / GetParam());
  ASSERT_GT(clip.motion.frame_count(), 1000);
  for (const Reading& reading : readings()) expect_picture_1(clip.motion, clip.glitches, reading, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Cmu, Picture1OnCmu, ::testing::Values("01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"));

TEST(Picture1OnBandaiNamco, TheThresholdIsTheInnerMinimumOfEq2sCurve) {
  const std::vector<std::filesystem::path> corpus = keyscope::test::bandai_namco_clips();
  SKIP_WITHOUT_BANDAI_NAMCO(corpus);
  for (const std::filesystem::path& path : corpus) {
    const Prepared clip = read_as_the_commands_do(path);
    for (const Reading& reading : readings()) expect_picture_1(clip.motion, clip.glitches, reading, path.filename().string());
  }
}

}  // namespace
