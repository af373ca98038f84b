// Cluster and ClusterStatistics (extract/src/isodata_detail.hpp): the members of an ISODATA
// cluster as a run or a sorted list, and the sums, centre, spread and dispersion §5's split and
// merge rules read, against the same quantities computed from the frames directly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "isodata_detail.hpp"
#include "keyscope/extract/distance.hpp"
#include "synthetic.hpp"

namespace kb = keyscope::base;
namespace kd = keyscope::extract::detail;
namespace ke = keyscope::extract;

namespace {

std::vector<int> frames_of(const kd::Cluster& cluster) {
  std::vector<int> frames;
  cluster.for_each_frame([&](int f) { frames.push_back(f); });
  return frames;
}

kd::Cluster run(int first, int last) {
  kd::Cluster cluster;
  cluster.first = first;
  cluster.last = last;
  return cluster;
}

kd::Cluster list(std::vector<int> frames) {
  kd::Cluster cluster;
  cluster.assign(std::move(frames));
  return cluster;
}

// A clip whose features differ in every frame and channel, and its Eq. 1 distance.
struct Fixture {
  kb::MotionData motion = ke::synthetic::wavy_clip(40, 3);
  ke::FrameDistance distance{motion, ke::hierarchy_weights(motion), ke::AngleDifference::Wrapped};
  int dims = distance.dimension();
  std::vector<double> scratch = std::vector<double>(static_cast<std::size_t>(3 * dims));
};

TEST(Cluster, MembersAreARunOrASortedList) {
  EXPECT_EQ(frames_of(run(3, 7)), (std::vector<int>{3, 4, 5, 6}));
  EXPECT_TRUE(list({2, 3, 4}).is_run());  // consecutive frames are kept as a run
  const kd::Cluster gappy = list({1, 4, 9});
  EXPECT_FALSE(gappy.is_run());
  EXPECT_EQ(gappy.size(), 3);
  EXPECT_EQ(gappy.first, 1);
  EXPECT_EQ(gappy.last, 10);
  EXPECT_EQ(frames_of(gappy), (std::vector<int>{1, 4, 9}));
}

TEST(Cluster, AddedMembersStayARunWhenTheyFollowAndAreMergedInOrderOtherwise) {
  kd::Cluster a = run(0, 3);
  a.add_members(run(3, 5));
  EXPECT_TRUE(a.is_run());
  EXPECT_EQ(frames_of(a), (std::vector<int>{0, 1, 2, 3, 4}));

  kd::Cluster b = run(0, 3);
  b.add_members(list({5, 7}));
  EXPECT_FALSE(b.is_run());
  EXPECT_EQ(frames_of(b), (std::vector<int>{0, 1, 2, 5, 7}));

  kd::Cluster c = list({0, 2});
  c.add_members(list({1, 3}));  // interleaved, and together consecutive
  EXPECT_TRUE(c.is_run());
  EXPECT_EQ(frames_of(c), (std::vector<int>{0, 1, 2, 3}));
}

TEST(ClusterStatistics, RowIsTheMembersSumsSquaresAndMean) {
  Fixture fx;
  const kd::ClusterStatistics statistics(fx.distance, fx.motion.frame_count());
  for (const kd::Cluster& cluster : {run(3, 9), list({1, 4, 10, 22})}) {
    std::vector<double> row(static_cast<std::size_t>(3 * fx.dims));
    statistics.fill_row(cluster, row.data());
    for (int k = 0; k < fx.dims; ++k) {
      double sum = 0.0;
      double squares = 0.0;
      cluster.for_each_frame([&](int f) {
        sum += fx.distance.row(f)[k];
        squares += fx.distance.row(f)[k] * fx.distance.row(f)[k];
      });
      EXPECT_EQ(row[static_cast<std::size_t>(k)], sum) << "feature " << k;
      EXPECT_EQ(row[static_cast<std::size_t>(fx.dims + k)], squares) << "feature " << k;
      EXPECT_EQ(row[static_cast<std::size_t>(2 * fx.dims + k)], sum / cluster.size()) << "feature " << k;
    }
  }
}

TEST(ClusterStatistics, ASingleFrameKeepsNoRowAndItsCentreIsTheFrameBitForBit) {
  Fixture fx;
  kd::ClusterStatistics statistics(fx.distance, fx.motion.frame_count());
  kd::Cluster single = run(12, 13);
  statistics.place(single);
  EXPECT_EQ(single.slot, -1);
  statistics.recompute(single, fx.scratch.data());
  const double* centre = statistics.centre(single, fx.scratch.data());
  for (int k = 0; k < fx.dims; ++k) EXPECT_EQ(centre[k], fx.distance.row(12)[k]) << "feature " << k;
  EXPECT_EQ(single.max_std, 0.0);

  kd::Cluster pair = run(12, 14);  // two frames: a stored row, given back when released
  statistics.place(pair);
  EXPECT_GE(pair.slot, 0);
  statistics.release(pair);
  EXPECT_EQ(pair.slot, -1);
}

TEST(ClusterStatistics, SpreadIsTheLargestPerFeatureStandardDeviationAndItsFirstFeature) {
  Fixture fx;
  kd::ClusterStatistics statistics(fx.distance, fx.motion.frame_count());
  for (kd::Cluster cluster : {run(0, 40), run(5, 17), list({2, 9, 30, 31, 38})}) {
    statistics.place(cluster);
    statistics.recompute(cluster, fx.scratch.data());
    EXPECT_FALSE(cluster.spread_valid) << "a recompute leaves the spread to be computed when asked";
    statistics.ensure_spread(cluster, fx.scratch.data());
    EXPECT_TRUE(cluster.spread_valid);
    double largest = 0.0;
    int widest = 0;
    for (int k = 0; k < fx.dims; ++k) {
      double sum = 0.0;
      double squares = 0.0;
      cluster.for_each_frame([&](int f) {
        sum += fx.distance.row(f)[k];
        squares += fx.distance.row(f)[k] * fx.distance.row(f)[k];
      });
      const double mean = sum / cluster.size();
      const double sd = std::sqrt(std::max(0.0, squares / cluster.size() - mean * mean));
      if (sd > largest) {
        largest = sd;
        widest = k;
      }
    }
    EXPECT_GT(largest, 0.0);
    EXPECT_EQ(cluster.max_std, largest);
    EXPECT_EQ(cluster.widest, widest);
    EXPECT_FALSE(cluster.dispersion_valid);
    statistics.release(cluster);
  }
}

TEST(ClusterStatistics, MergedStatisticsAreThoseOfAllTheFrames) {
  Fixture fx;
  kd::ClusterStatistics statistics(fx.distance, fx.motion.frame_count());
  for (const bool single_into : {false, true}) {
    kd::Cluster into = single_into ? run(7, 8) : run(0, 8);
    kd::Cluster from = run(8, 19);
    statistics.place(into);
    statistics.place(from);
    statistics.recompute(into, fx.scratch.data());
    statistics.recompute(from, fx.scratch.data());
    const int size = into.size() + from.size();
    statistics.ensure_spread(into, fx.scratch.data());
    statistics.merge(into, from, size, fx.scratch.data());
    EXPECT_GE(into.slot, 0);  // a single frame's statistics become a stored row
    EXPECT_FALSE(into.spread_valid) << "a merge leaves the spread of the merged frames to compute";
    EXPECT_FALSE(into.dispersion_valid);
    into.add_members(from);
    statistics.release(from);

    std::vector<double> direct(static_cast<std::size_t>(3 * fx.dims));
    statistics.fill_row(into, direct.data());
    const double* merged = statistics.stats(into, fx.scratch.data());
    for (int k = 0; k < 2 * fx.dims; ++k)  // the same sums, added in another order
      EXPECT_NEAR(merged[k], direct[static_cast<std::size_t>(k)], 1e-9 * (1.0 + std::abs(direct[static_cast<std::size_t>(k)])));
    for (int k = 0; k < fx.dims; ++k)  // the centre is the merged sum over the merged count, exactly
      EXPECT_EQ(merged[2 * fx.dims + k], merged[k] / size);
    statistics.release(into);
  }
}

TEST(ClusterStatistics, MeanDistanceIsTheMembersMeanEq1DistanceToTheCentre) {
  Fixture fx;
  kd::ClusterStatistics statistics(fx.distance, fx.motion.frame_count());
  kd::Cluster cluster = list({3, 4, 5, 20, 21, 33});
  statistics.place(cluster);
  statistics.recompute(cluster, fx.scratch.data());
  const double* centre = statistics.centre(cluster, fx.scratch.data());
  double total = 0.0;
  cluster.for_each_frame([&](int f) { total += fx.distance(fx.distance.row(f), centre); });
  EXPECT_GT(total, 0.0);
  EXPECT_EQ(statistics.mean_distance(cluster, fx.scratch.data()), total / cluster.size());
}

}  // namespace
