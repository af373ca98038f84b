// The methods beyond the paper on the real CMU clips: the fast optimum against the plain
// programme, the optimum against Eq. 7 as the extract code computes it, every registered method
// above the optimum's floor, and the error budget in degrees and in joint positions.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/error.hpp"
#include "keyscope/extract/max_error.hpp"
#include "keyscope/extract/methods.hpp"
#include "keyscope/extract/optimal.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "analysis/clip_checks.hpp"
#include "../bandai_namco.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/forward_kinematics.hpp"
#include "kmeans_reference.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;
namespace km = keyscope::motion;

namespace {

// The clip as every command reads it: angles made continuous (the Euler filter), so the optimum
// and the budgets are those of Eq. 7 on continuous angles, what `keyscope extract` reports.
// `filtered` false: the file's numbers (`--euler-filter off`).
km::Clip load(const std::string& name, bool filtered = true) {
  km::BvhReadResult result = km::read_bvh_file(std::string(KEYSCOPE_CMU_DIR) + "/" + name);
  if (!result.ok()) {
    ADD_FAILURE() << result.error->to_string();
    return {};
  }
  if (filtered) keyscope::analysis::make_angles_continuous(*result.clip);
  return std::move(*result.clip);
}

kb::MotionData prefix(const kb::MotionData& motion, int frames) {
  kb::MotionData cut = motion;
  cut.channels = motion.channels.topRows(frames);
  return cut;
}

}  // namespace

class MethodsOnCmu : public ::testing::TestWithParam<const char*> {};

TEST_P(MethodsOnCmu, FastOptimumEqualsThePlainProgrammeAndEq7) {
  // On the file's numbers: their wraps are where the optimiser's repair and gap paths (checked
  // below to run) happen on these clips; the programme is exact on any channel matrix.
  const km::Clip clip = load(GetParam(), false);
  ASSERT_GT(clip.frame_count, 1200);
  const kb::MotionData motion = prefix(km::to_motion_data(clip), 1200);
  const ke::ChordCost cost(motion.channels, motion.rotation_columns());
  int repaired = 0;  // answers for which fact 4 found long segments that relax, added them, re-ran
  int gaps = 0;      // counts no price gives (a duality gap): the layered programme decided
  // 8 keys: a duality gap on the first 1200 frames of every one of the three clips.
  for (int k : {2, 8, 12, 50, 98}) {  // 50 = floor(1200/25) + 2
    const ke::OptimalResult plain = ke::optimal_keys_plain(cost, k);
    const ke::OptimalResult fast = ke::optimal_keys(cost, k);
    repaired += fast.stats.segment_cap > 0 && fast.stats.repair_rounds > 0;
    gaps += !fast.stats.certified_by_lagrangian;
    EXPECT_NEAR(fast.cost, plain.cost, 1e-9 * plain.cost) << GetParam() << " k " << k;
    // The objective is Eq. 7's sum under the project's own linear reconstruction.
    const ke::ChannelError eq7 =
        ke::rotation_channel_error(motion, ke::reconstruct(motion, fast.keys, ke::Interpolation::Linear));
    EXPECT_NEAR(eq7.sum_squared, fast.cost, 1e-9 * fast.cost);
    EXPECT_NEAR(cost.key_set_direct(fast.keys), fast.cost, 1e-9 * fast.cost);
  }
  // The search for relaxing long segments (optimal.cpp, long_segments_that_relax) is exercised on
  // every clip and its answer checked against the plain programme above.
  EXPECT_GT(repaired, 0) << GetParam();
  EXPECT_GT(gaps, 0) << GetParam();  // and so is the gap path (trimmed bound, Lagrangian filter)
}

// The fast optimum with pins against the plain programme on a shorter prefix of each clip (the
// pinned graph's price search and long-segment check on real motion, repairs included).
TEST_P(MethodsOnCmu, PinnedFastOptimumEqualsThePlainProgramme) {
  const km::Clip clip = load(GetParam(), false);
  ASSERT_GT(clip.frame_count, 600);
  const kb::MotionData motion = prefix(km::to_motion_data(clip), 600);
  const ke::ChordCost cost(motion.channels, motion.rotation_columns());
  for (const kb::KeySet& pins : {kb::KeySet{300}, kb::KeySet{5, 211, 212, 590}}) {
    for (int k : {9, 26, 40}) {
      const ke::OptimalResult plain = ke::optimal_keys_plain(cost, k, pins);
      const ke::OptimalResult fast = ke::optimal_keys(cost, k, {true, pins});
      EXPECT_NEAR(fast.cost, plain.cost, 1e-9 * plain.cost) << GetParam() << " k " << k;
      for (int pin : pins) EXPECT_TRUE(std::binary_search(fast.keys.begin(), fast.keys.end(), pin)) << pin;
    }
  }
}

// As the commands read the clip: the optimum is the minimum of Eq. 7 on continuous angles.
TEST_P(MethodsOnCmu, OnContinuousAnglesTheOptimumIsEq7sMinimum) {
  const km::Clip clip = load(GetParam());
  const kb::MotionData motion = prefix(km::to_motion_data(clip), 1200);
  const ke::ChordCost cost(motion.channels, motion.rotation_columns());
  for (int k : {8, 50}) {
    const ke::OptimalResult fast = ke::optimal_keys(cost, k);
    EXPECT_NEAR(fast.cost, ke::optimal_keys_plain(cost, k).cost, 1e-9 * fast.cost) << GetParam() << " k " << k;
    const ke::ChannelError eq7 =
        ke::rotation_channel_error(motion, ke::reconstruct(motion, fast.keys, ke::Interpolation::Linear));
    EXPECT_NEAR(eq7.sum_squared, fast.cost, 1e-9 * fast.cost);
  }
}

TEST_P(MethodsOnCmu, EveryRegisteredMethodSitsOnOrAboveTheOptimum) {
  const km::Clip clip = load(GetParam());
  const kb::MotionData motion = km::to_motion_data(clip);
  const int n = motion.frame_count();
  const ke::Settings settings;
  const int count = n / 25 + 2;
  const kb::KeySet optimum = ke::select_keys("optimal", motion, settings, count);
  ASSERT_EQ(static_cast<int>(optimum.size()), count);
  const double floor =
      ke::rotation_channel_error(motion, ke::reconstruct(motion, optimum)).sum_squared;
  for (const char* name : {"uniform", "saliency", "minimax", "simplify", "kmeans"}) {
    const kb::KeySet keys = ke::select_keys(name, motion, settings, count);
    ASSERT_EQ(static_cast<int>(keys.size()), count) << name;
    EXPECT_EQ(keys.front(), 0) << name;
    EXPECT_EQ(keys.back(), n - 1) << name;
    EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end()) &&
                std::adjacent_find(keys.begin(), keys.end()) == keys.end()) << name;
    const double sum = ke::rotation_channel_error(motion, ke::reconstruct(motion, keys)).sum_squared;
    EXPECT_GE(sum, floor * (1 - 1e-9)) << name;
  }
}

TEST_P(MethodsOnCmu, ErrorBudgetsHoldAndLoseTheirToleranceWithOneKeyFewer) {
  const km::Clip clip = load(GetParam());
  const kb::MotionData motion = km::to_motion_data(clip);
  const int n = motion.frame_count();
  const ke::ChordCost channels(motion.channels, motion.rotation_columns());
  const ke::SegmentMaxError degrees = ke::channel_max_error(channels);
  const km::PositionMatrix positions = km::world_positions_all_frames(clip);
  const ke::ChordCost position_bounds(positions);
  const ke::SegmentMaxError distance = ke::point_max_error(positions);
  struct Budget {
    const ke::SegmentMaxError& error;
    const ke::ChordCost& bounds;
    double tolerance;
  };
  for (const Budget& budget : {Budget{degrees, channels, 5.0}, Budget{degrees, channels, 10.0},
                               Budget{distance, position_bounds, 0.5}, Budget{distance, position_bounds, 1.0}}) {
    const ke::SegmentMaxError& error = budget.error;
    const double tolerance = budget.tolerance;
    const kb::KeySet keys = ke::budget_keys(error, budget.bounds, tolerance);
    ASSERT_GT(keys.size(), 2u);
    EXPECT_LE(ke::key_set_max_error(error, keys), tolerance);
    EXPECT_GT(ke::minimax_keys(error, n, static_cast<int>(keys.size()) - 1).max_error, tolerance);
  }
}

TEST_P(MethodsOnCmu, KMeansGivesThePlainLloydKeys) {
  // Hamerly's bounds skip frames; the keys are those of every distance in every iteration.
  const kb::MotionData motion = km::to_motion_data(load(GetParam()));
  const ke::ChordCost cost(motion.channels, motion.rotation_columns());
  for (const int keys : {12, motion.frame_count() / 25 + 2}) {
    const ke::KMeansOptions options{keys, 50};
    EXPECT_EQ(ke::kmeans_keys(cost, options), ke::testing::plain_lloyd_kmeans_keys(cost, options)) << keys;
  }
}

TEST(MethodsOnBandaiNamco, KMeansGivesThePlainLloydKeys) {
  const std::vector<std::filesystem::path> clips = keyscope::test::bandai_namco_clips();
  SKIP_WITHOUT_BANDAI_NAMCO(clips);
  for (const std::filesystem::path& path : clips) {
    km::BvhReadResult read = km::read_bvh_file(path.string());
    ASSERT_TRUE(read.ok()) << path;
    keyscope::analysis::make_angles_continuous(*read.clip);
    const kb::MotionData motion = km::to_motion_data(*read.clip);
    const ke::ChordCost cost(motion.channels, motion.rotation_columns());
    const ke::KMeansOptions options{motion.frame_count() / 25 + 2, 50};
    EXPECT_EQ(ke::kmeans_keys(cost, options), ke::testing::plain_lloyd_kmeans_keys(cost, options)) << path;
  }
}

INSTANTIATE_TEST_SUITE_P(Clips, MethodsOnCmu,
                         ::testing::Values("01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"));
