// The cubic error budget (max_error.hpp, the CubicCost overload) against a search with no
// stopping rule and no skipped measure: the same breadth-first search where every start measures
// every end up to the next pin, so its keys are the earliest set of the fewest keys by
// definition; and the fewest count against a dynamic programme over every segment. On random
// walks and on prefixes of the CMU clips (world positions and rotation channels), with pins.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "keyscope/extract/cubic_cost.hpp"
#include "keyscope/extract/max_error.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/clip_analysis.hpp"
#include "keyscope/motion/forward_kinematics.hpp"
#include "random_motion.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;
namespace km = keyscope::motion;

namespace {

using keyscope::testing::random_motion;

std::vector<char> pin_flags(int n, const kb::KeySet& pins) {
  std::vector<char> is_pin(static_cast<size_t>(n), 0);
  for (const int p : pins)
    if (p > 0 && p < n - 1) is_pin[static_cast<size_t>(p)] = 1;
  return is_pin;
}

// Whether each segment (i, j) is within the tolerance, measured: within[i * n + j].
std::vector<char> segments_within(const ke::SegmentMaxError& error, int n, double tolerance) {
  std::vector<char> within(static_cast<size_t>(n) * n, 0);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) within[static_cast<size_t>(i) * n + j] = error(i, j, tolerance) <= tolerance;
  return within;
}

// Breadth-first over key frames, each start trying every end up to (and not beyond) the first
// pin after it: the definition of the budget's answer.
kb::KeySet every_segment_search(const std::vector<char>& within, int n, const kb::KeySet& pins) {
  const std::vector<char> is_pin = pin_flags(n, pins);
  std::vector<int> parent(static_cast<size_t>(n), -1);
  std::vector<char> reached(static_cast<size_t>(n), 0);
  std::vector<int> queue{0};
  reached[0] = 1;
  for (size_t head = 0; head < queue.size() && !reached[static_cast<size_t>(n - 1)]; ++head) {
    const int i = queue[head];
    for (int j = i + 1; j < n; ++j) {
      if (!reached[static_cast<size_t>(j)] && within[static_cast<size_t>(i) * n + j]) {
        reached[static_cast<size_t>(j)] = 1;
        parent[static_cast<size_t>(j)] = i;
        queue.push_back(j);
      }
      if (is_pin[static_cast<size_t>(j)]) break;
    }
  }
  kb::KeySet keys;
  for (int j = n - 1; j >= 0; j = parent[static_cast<size_t>(j)]) keys.push_back(j);
  std::reverse(keys.begin(), keys.end());
  return keys;
}

// The fewest keys by a dynamic programme over every segment that jumps over no pin.
int fewest_keys(const std::vector<char>& within, int n, const kb::KeySet& pins) {
  const std::vector<char> is_pin = pin_flags(n, pins);
  std::vector<int> fewest(static_cast<size_t>(n), 1 << 20);
  fewest[0] = 1;
  for (int j = 1; j < n; ++j)
    for (int i = j - 1; i >= 0; --i) {
      if (within[static_cast<size_t>(i) * n + j])
        fewest[static_cast<size_t>(j)] = std::min(fewest[static_cast<size_t>(j)], fewest[static_cast<size_t>(i)] + 1);
      if (is_pin[static_cast<size_t>(i)]) break;  // a segment from before i would jump over it
    }
  return fewest[static_cast<size_t>(n - 1)];
}

// Every pin set on one measure and tolerance: the budget's keys are the search's, as few as the
// programme's, within the tolerance, and hold the pins.
void expect_the_searchs_keys(const ke::SegmentMaxError& error, const ke::CubicCost& bounds, double tolerance,
                             const std::vector<kb::KeySet>& pin_sets, const std::string& what) {
  const int n = bounds.frame_count();
  const std::vector<char> within = segments_within(error, n, tolerance);
  for (const kb::KeySet& pins : pin_sets) {
    const std::string where = what + ", " + std::to_string(pins.size()) + " pins";
    const kb::KeySet keys = ke::budget_keys(error, bounds, tolerance, pins);
    EXPECT_EQ(keys, every_segment_search(within, n, pins)) << where;
    EXPECT_EQ(static_cast<int>(keys.size()), fewest_keys(within, n, pins)) << where;
    EXPECT_LE(ke::key_set_max_error(error, keys), tolerance) << where;
    for (const int p : pins) EXPECT_TRUE(std::binary_search(keys.begin(), keys.end(), p)) << where << ": pin " << p;
  }
}

TEST(CubicBudget, IsTheSearchOfEverySegmentOnRandomWalks) {
  for (unsigned seed = 0; seed < 5; ++seed) {
    const int n = 160 + 20 * static_cast<int>(seed);
    const kb::ChannelMatrix m = random_motion(n, 4, 700 + seed);
    const ke::CubicCost cost(m);
    const ke::SegmentMaxError channels = ke::cubic_channel_max_error(cost);
    // Other walks as 2 points in space, for the Euclidean measure.
    const kb::ChannelMatrix positions = random_motion(n, 6, 800 + seed);
    const ke::CubicCost position_bounds(positions);
    const ke::SegmentMaxError points = ke::cubic_point_max_error(positions);
    const std::vector<kb::KeySet> pin_sets{{}, {37}, {5, 6, n - 40}};
    for (const double tolerance : {0.2, 0.7, 2.0, 6.0}) {
      const std::string what = "seed " + std::to_string(seed) + ", tolerance " + std::to_string(tolerance);
      expect_the_searchs_keys(channels, cost, tolerance, pin_sets, what + ", channels");
      expect_the_searchs_keys(points, position_bounds, tolerance, pin_sets, what + ", points");
    }
  }
}

km::Clip load(const std::string& name) {
  km::BvhReadResult result = km::read_bvh_file(std::string(KEYSCOPE_CMU_DIR) + "/" + name);
  if (!result.ok()) {
    ADD_FAILURE() << result.error->to_string();
    return {};
  }
  return std::move(*result.clip);
}

TEST(CubicBudget, IsTheSearchOfEverySegmentOnCmuPrefixes) {
  constexpr int kFrames = 150;
  for (const std::string name : {"01_01.bvh", "01_03.bvh"}) {
    const km::Clip clip = load(name);
    const kb::MotionData motion = km::to_motion_data(clip);
    ASSERT_GT(motion.frame_count(), kFrames);
    const double cm = 0.01 / km::meters_per_unit(km::guess_units(clip).unit);
    // The first frames of the clip: world positions (--max-error 1cm, 5mm) ...
    const kb::ChannelMatrix positions = km::world_positions_all_frames(clip).topRows(kFrames);
    const ke::CubicCost position_bounds(positions);
    const ke::SegmentMaxError points = ke::cubic_point_max_error(positions);
    // ... and rotation channels (--max-error 2deg, 5deg).
    const std::vector<int> columns = motion.rotation_columns();
    kb::ChannelMatrix rotations(kFrames, static_cast<Eigen::Index>(columns.size()));
    for (std::size_t c = 0; c < columns.size(); ++c)
      rotations.col(static_cast<Eigen::Index>(c)) = motion.channels.col(columns[c]).head(kFrames);
    const ke::CubicCost channel_bounds(rotations);
    const ke::SegmentMaxError degrees = ke::cubic_channel_max_error(channel_bounds);
    const std::vector<kb::KeySet> pin_sets{{}, {50, 51, 97}};
    expect_the_searchs_keys(points, position_bounds, cm, pin_sets, name + ", 1cm");
    expect_the_searchs_keys(points, position_bounds, 0.5 * cm, pin_sets, name + ", 5mm");
    expect_the_searchs_keys(degrees, channel_bounds, 2.0, pin_sets, name + ", 2deg");
    expect_the_searchs_keys(degrees, channel_bounds, 5.0, pin_sets, name + ", 5deg");
  }
}

}  // namespace
