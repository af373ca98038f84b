// Step 3's initial classes (extract/src/isodata_detail.hpp): the adjacent cut and the centre
// scan on hand-made clips whose classes are known, and the centre scan on a pool of threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "isodata_detail.hpp"
#include "keyscope/base/parallel.hpp"
#include "keyscope/extract/distance.hpp"
#include "synthetic.hpp"

namespace kb = keyscope::base;
namespace kd = keyscope::extract::detail;
namespace ke = keyscope::extract;

namespace {

// One joint (weight 1) whose first rotation channel takes `angles`, frame by frame: the Eq. 1
// distance of two frames is the difference of their angles.
kb::MotionData one_channel(const std::vector<double>& angles) {
  kb::MotionData motion = ke::synthetic::chain_skeleton(1, static_cast<int>(angles.size()));
  for (std::size_t f = 0; f < angles.size(); ++f) motion.channels(static_cast<Eigen::Index>(f), 3) = angles[f];
  return motion;
}

ke::FrameDistance distance_of(const kb::MotionData& motion) {
  return ke::FrameDistance(motion, ke::hierarchy_weights(motion), ke::AngleDifference::Wrapped);
}

TEST(InitialClasses, AdjacentCutStartsAClassWhereTheStepReachesT) {
  const kb::MotionData motion = one_channel({0, 0, 10, 10, 10, 30, 30, 35});
  const ke::FrameDistance distance = distance_of(motion);
  const std::vector<double> dif = distance.adjacent_differences();
  ASSERT_EQ(dif, (std::vector<double>{0, 10, 0, 0, 20, 0, 5}));
  EXPECT_EQ(kd::initial_classes(distance, dif, 10.0, ke::InitialClasses::AdjacentCut, nullptr),
            (std::vector<int>{0, 0, 1, 1, 1, 2, 2, 2}));
  // D_T = 0: only steps above 0 start a class.
  EXPECT_EQ(kd::initial_classes(distance, dif, 0.0, ke::InitialClasses::AdjacentCut, nullptr),
            (std::vector<int>{0, 0, 1, 1, 1, 2, 2, 3}));
}

TEST(InitialClasses, CentreScanComparesEachFrameWithItsClassMean) {
  // Steps of 4 never reach T = 7, but the drift from the class's running mean does: frame 2 (8)
  // is 6 from the mean 2 of frames 0-1 and joins; frame 3 (12) is 8 from the mean 4 of frames
  // 0-2 and starts a class; frame 4 (16) is 4 from that class's mean 12.
  const kb::MotionData motion = one_channel({0, 4, 8, 12, 16});
  const ke::FrameDistance distance = distance_of(motion);
  const std::vector<double> dif = distance.adjacent_differences();
  EXPECT_EQ(kd::initial_classes(distance, dif, 7.0, ke::InitialClasses::CentreScan, nullptr),
            (std::vector<int>{0, 0, 0, 1, 1}));
  EXPECT_EQ(kd::initial_classes(distance, dif, 7.0, ke::InitialClasses::AdjacentCut, nullptr),
            (std::vector<int>(5, 0)));
  EXPECT_EQ(kd::centre_scan_starts(distance, 7.0, nullptr), (std::vector<char>{1, 0, 0, 1, 0}));
}

TEST(InitialClasses, AConstantClipIsOneClassUnderBothRules) {
  const kb::MotionData motion = one_channel(std::vector<double>(50, 12.5));
  const ke::FrameDistance distance = distance_of(motion);
  const std::vector<double> dif = distance.adjacent_differences();
  for (const ke::InitialClasses rule : {ke::InitialClasses::CentreScan, ke::InitialClasses::AdjacentCut})
    EXPECT_EQ(kd::initial_classes(distance, dif, 0.0, rule, nullptr), std::vector<int>(50, 0));
}

TEST(InitialClasses, CentreScanOnAnyNumberOfThreadsGivesTheOneThreadStarts) {
  // Long enough for a block per thread (1024 frames at least each).
  const kb::MotionData motion = ke::synthetic::wavy_clip(6000, 6);
  const ke::FrameDistance distance = distance_of(motion);
  std::vector<double> dif = distance.adjacent_differences();
  std::nth_element(dif.begin(), dif.begin() + dif.size() / 2, dif.end());
  for (const double D_T : {dif[dif.size() / 2], 3.0 * dif[dif.size() / 2]}) {
    const std::vector<char> alone = kd::centre_scan_starts(distance, D_T, nullptr);
    int starts = 0;
    for (char start : alone) starts += start;
    EXPECT_GT(starts, 10) << "T = " << D_T;  // many classes: the blocks' guesses are tested
    for (int threads : {2, 3, 5}) {
      kb::WorkerPool pool(threads);
      EXPECT_EQ(kd::centre_scan_starts(distance, D_T, &pool), alone) << threads << " threads, T = " << D_T;
    }
  }
}

}  // namespace
