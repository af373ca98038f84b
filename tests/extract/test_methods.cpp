// The methods beyond the paper side by side: every one gives the count asked for, with the
// ends, and none beats the exact optimum; the registry of every method by name.
#include <gtest/gtest.h>

#include <stdexcept>

#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/kmeans.hpp"
#include "keyscope/extract/max_error.hpp"
#include "keyscope/extract/methods.hpp"
#include "keyscope/extract/optimal.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/extract/simplify.hpp"
#include "random_motion.hpp"
#include "synthetic.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

using keyscope::testing::expect_valid_key_set;
using keyscope::testing::random_motion;

TEST(Methods, EveryMethodReturnsTheCountAskedForWithTheEnds) {
  const kb::ChannelMatrix m = random_motion(700, 9, 55);
  const ke::ChordCost cost(m);
  const double optimum_floor = ke::optimal_keys(cost, 30).cost;
  for (int k : {2, 3, 10, 30, 100, 700}) {
    const kb::KeySet simplified = ke::simplify_keys(cost, {k, 0.0});
    expect_valid_key_set(simplified, 700, k);
    const kb::KeySet clustered = ke::kmeans_keys(cost, {k, 50});
    expect_valid_key_set(clustered, 700, k);
    const ke::MinimaxResult minimax = ke::minimax_keys(ke::channel_max_error(cost), 700, k);
    expect_valid_key_set(minimax.keys, 700, k);
    if (k == 30) {
      // The optimum is the floor of every method's squared error.
      EXPECT_GE(cost.key_set(simplified), optimum_floor * (1 - 1e-9));
      EXPECT_GE(cost.key_set(clustered), optimum_floor * (1 - 1e-9));
      EXPECT_GE(cost.key_set(minimax.keys), optimum_floor * (1 - 1e-9));
    }
  }
  // Deterministic: the same input, the same keys.
  EXPECT_EQ(ke::kmeans_keys(cost, {30, 50}), ke::kmeans_keys(cost, {30, 50}));
}

TEST(Methods, RegistryByNameAndExactCounts) {
  const ke::synthetic::PoseClip clip = ke::synthetic::pose_clip(4, 50, 20);
  ASSERT_NE(ke::find_key_method("isodata"), nullptr);
  EXPECT_EQ(ke::find_key_method("nope"), nullptr);
  EXPECT_THROW(ke::select_keys("nope", clip.motion, {}, 5), std::invalid_argument);
  for (const ke::KeyMethod& method : ke::key_methods()) {
    const kb::KeySet keys = ke::select_keys(method.name, clip.motion, {}, 9);
    EXPECT_NO_THROW(ke::check_key_set(keys, clip.motion.frame_count()));
    if (method.honours_key_count) {
      EXPECT_EQ(keys.size(), 9u) << method.name;
    }
    const kb::KeySet own = ke::select_keys(method.name, clip.motion, {}, 0);
    if (method.honours_key_count) {
      EXPECT_EQ(static_cast<int>(own.size()), clip.motion.frame_count() / 25 + 2) << method.name;
    }
  }
}

}  // namespace
