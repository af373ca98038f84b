// Pinned frames (forced keys): the exact optimum and the error budget among the key sets that hold
// them, against brute force and the plain programme; the other methods add them to their keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/max_error.hpp"
#include "keyscope/extract/methods.hpp"
#include "keyscope/extract/optimal.hpp"
#include "random_motion.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

using keyscope::testing::expect_valid_key_set;
using keyscope::testing::random_motion;
using keyscope::testing::relative;

bool holds(const kb::KeySet& keys, const kb::KeySet& pins) {
  return std::all_of(pins.begin(), pins.end(),
                     [&](int p) { return std::binary_search(keys.begin(), keys.end(), p); });
}

// Every key set of the clip (first and last frame in) that holds the pins, as a callback.
template <typename Visit>
void every_key_set_holding(int frames, const kb::KeySet& pins, Visit visit) {
  for (int mask = 0; mask < (1 << (frames - 2)); ++mask) {
    kb::KeySet keys{0};
    for (int t = 0; t < frames - 2; ++t)
      if (mask & (1 << t)) keys.push_back(t + 1);
    keys.push_back(frames - 1);
    if (holds(keys, pins)) visit(keys);
  }
}

double brute_force_pinned_optimum(const ke::ChordCost& cost, int key_count, const kb::KeySet& pins) {
  double best = std::numeric_limits<double>::infinity();
  every_key_set_holding(cost.frame_count(), pins, [&](const kb::KeySet& keys) {
    if (static_cast<int>(keys.size()) == key_count) best = std::min(best, cost.key_set_direct(keys));
  });
  return best;
}

TEST(PinnedOptimal, MatchesBruteForceOnSmallClips) {
  const std::vector<kb::KeySet> pin_sets = {{5}, {1, 12}, {3, 4}, {7, 2, 7}, {0, 13, 6}};
  int pins_mattered = 0;
  for (unsigned seed = 0; seed < 5; ++seed) {
    const kb::ChannelMatrix m = random_motion(14, 4, 40 + seed);
    const ke::ChordCost cost(m);
    for (const kb::KeySet& pins : pin_sets) {
      const kb::KeySet forced = ke::forced_keys(pins, 14);
      for (int k = static_cast<int>(forced.size()); k <= 8; ++k) {
        const double brute = brute_force_pinned_optimum(cost, k, forced);
        if (brute > ke::optimal_keys(cost, k).cost * (1 + 1e-9)) ++pins_mattered;
        for (bool lagrangian : {true, false}) {
          ke::OptimalOptions options{lagrangian, pins};
          const ke::OptimalResult fast = ke::optimal_keys(cost, k, options);
          expect_valid_key_set(fast.keys, 14, k);
          EXPECT_TRUE(holds(fast.keys, forced)) << "seed " << seed << " k " << k;
          EXPECT_LE(relative(fast.cost, brute), 1e-9) << "seed " << seed << " k " << k;
        }
        const ke::OptimalResult plain = ke::optimal_keys_plain(cost, k, pins);
        expect_valid_key_set(plain.keys, 14, k);
        EXPECT_TRUE(holds(plain.keys, forced));
        EXPECT_LE(relative(plain.cost, brute), 1e-9) << "seed " << seed << " k " << k;
      }
    }
  }
  EXPECT_GT(pins_mattered, 20);  // the pins change the optimum, so the test sees the constraint
}

TEST(PinnedOptimal, MatchesThePlainProgrammeOnLargerClips) {
  int certified = 0;
  for (unsigned seed = 0; seed < 3; ++seed) {
    const kb::ChannelMatrix m = random_motion(400, 8, 200 + seed);
    const ke::ChordCost cost(m);
    for (const kb::KeySet& pins : {kb::KeySet{200}, kb::KeySet{3, 97, 98, 350}, kb::KeySet{1, 398}}) {
      for (int k : {6, 20, 45}) {
        const ke::OptimalResult plain = ke::optimal_keys_plain(cost, k, pins);
        EXPECT_TRUE(holds(plain.keys, pins));
        for (bool lagrangian : {true, false}) {
          const ke::OptimalResult fast = ke::optimal_keys(cost, k, {lagrangian, pins});
          expect_valid_key_set(fast.keys, 400, k);
          EXPECT_TRUE(holds(fast.keys, pins)) << "seed " << seed << " k " << k;
          EXPECT_LE(relative(fast.cost, plain.cost), 1e-9) << "seed " << seed << " k " << k;
          if (lagrangian && fast.stats.certified_by_lagrangian) ++certified;
        }
      }
    }
  }
  EXPECT_GT(certified, 0);  // the certificate path runs on the pinned graph too
}

// The price search (aimed and secant steps, the gap test at a crossing) and the halving search
// for long segments with the end-anchored bound, on many counts of random walks, with and
// without pins: the fast optimum's cost is the plain programme's every time, and both the
// certificate (with repairs) and the gap path are taken.
TEST(PinnedOptimal, PriceSearchAndLongSegmentCheckMatchThePlainProgrammeOnRandomWalks) {
  int certified = 0, repaired = 0, gaps = 0;
  for (unsigned seed = 0; seed < 3; ++seed) {
    const kb::ChannelMatrix m = random_motion(500, 5, 300 + seed);
    const ke::ChordCost cost(m);
    for (const kb::KeySet& pins : {kb::KeySet{}, kb::KeySet{180}, kb::KeySet{2, 61, 62, 300}}) {
      for (int k = 8; k <= 60; k += 4) {
        const ke::OptimalResult plain = ke::optimal_keys_plain(cost, k, pins);
        const ke::OptimalResult fast = ke::optimal_keys(cost, k, {true, pins});
        expect_valid_key_set(fast.keys, 500, k);
        EXPECT_TRUE(holds(fast.keys, pins)) << "seed " << seed << " k " << k;
        EXPECT_LE(relative(fast.cost, plain.cost), 1e-9) << "seed " << seed << " k " << k;
        certified += fast.stats.certified_by_lagrangian;
        repaired += fast.stats.repair_rounds > 0;
        gaps += !fast.stats.certified_by_lagrangian;
      }
    }
  }
  EXPECT_GT(certified, 0);
  EXPECT_GT(repaired, 0);
  EXPECT_GT(gaps, 0);
}

TEST(PinnedOptimal, APinOfTheOptimumChangesNothingAndTheCountCoversThePins) {
  const kb::ChannelMatrix m = random_motion(300, 6, 77);
  const ke::ChordCost cost(m);
  const ke::OptimalResult free = ke::optimal_keys(cost, 12);
  const ke::OptimalResult pinned = ke::optimal_keys(cost, 12, {true, {free.keys[4], free.keys[7]}});
  EXPECT_LE(relative(pinned.cost, free.cost), 1e-12);
  // Fewer keys asked than the pins and the ends: the forced keys themselves.
  const kb::KeySet pins{50, 100, 150, 200};
  EXPECT_EQ(ke::optimal_keys(cost, 3, {true, pins}).keys, (kb::KeySet{0, 50, 100, 150, 200, 299}));
  EXPECT_EQ(ke::optimal_keys_plain(cost, 2, pins).keys, (kb::KeySet{0, 50, 100, 150, 200, 299}));
  // Frames outside the clip are not keys (the caller refuses them).
  EXPECT_EQ(ke::forced_keys({-4, 300, 12, 12}, 300), (kb::KeySet{0, 12, 299}));
}

TEST(PinnedBudget, HasTheFewestKeysOfTheSetsThatHoldThePins) {
  int pins_mattered = 0;
  for (unsigned seed = 0; seed < 6; ++seed) {
    const kb::ChannelMatrix m = random_motion(13, 3, 500 + seed);
    const ke::ChordCost cost(m);
    const ke::SegmentMaxError error = ke::channel_max_error(cost);
    for (const kb::KeySet& pins : {kb::KeySet{6}, kb::KeySet{2, 3}, kb::KeySet{11, 1}}) {
      for (double tolerance : {0.3, 1.0, 3.0}) {
        int fewest = 13;
        every_key_set_holding(13, pins, [&](const kb::KeySet& keys) {
          if (ke::key_set_max_error(error, keys) <= tolerance)
            fewest = std::min(fewest, static_cast<int>(keys.size()));
        });
        const kb::KeySet keys = ke::budget_keys(error, cost, tolerance, pins);
        EXPECT_EQ(static_cast<int>(keys.size()), fewest) << "seed " << seed << " tolerance " << tolerance;
        EXPECT_TRUE(holds(keys, pins));
        EXPECT_LE(ke::key_set_max_error(error, keys), tolerance);
        if (fewest > static_cast<int>(ke::budget_keys(error, cost, tolerance).size())) ++pins_mattered;
      }
    }
  }
  EXPECT_GT(pins_mattered, 5);
}

TEST(PinnedMethods, TheOtherMethodsAddThePinsToTheirOwnKeys) {
  kb::MotionData motion;
  motion.frame_time = 1.0 / 120.0;
  motion.channels = random_motion(240, 6, 9);
  kb::JointChannels joint;
  joint.name = "j";
  joint.rotation_column = {0, 1, 2};
  joint.rotation_count = 3;
  motion.joints = {joint, joint};
  motion.joints[1].rotation_column = {3, 4, 5};
  const kb::KeySet pins{7, 130, 7};
  for (const char* name : {"uniform", "simplify", "minimax"}) {
    const kb::KeySet own = ke::select_keys(name, motion, {}, 10);
    const kb::KeySet keys = ke::select_keys(name, motion, {}, 10, pins);
    EXPECT_EQ(keys, ke::with_pins(own, pins)) << name;
    EXPECT_FALSE(ke::forces_pins(name));
  }
  // The optimum keeps the count and holds the pins.
  const kb::KeySet optimal = ke::select_keys("optimal", motion, {}, 10, pins);
  EXPECT_EQ(optimal.size(), 10u);
  EXPECT_TRUE(holds(optimal, {7, 130}));
  EXPECT_TRUE(ke::forces_pins("optimal"));
}

}  // namespace
