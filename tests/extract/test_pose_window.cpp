// Pose-space ISODATA with the temporal candidate window (Settings::pose_window_seconds, the §6
// reading of docs/paper-readings.md): the window's reassignment against brute-force oracles, the
// pipeline with W >= N against the exhaustive reassignment of classic ISODATA (the code before
// the window, kept here only as the oracle), determinism, the behaviour the window changes, and
// the validation of W. Synthetic clips and the CMU clips.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>

#include "cmu_motion.hpp"
#include "isodata_detail.hpp"
#include "keyscope/extract/distance.hpp"
#include "keyscope/extract/isodata.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "synthetic.hpp"

namespace kb = keyscope::base;
namespace kd = keyscope::extract::detail;
namespace ke = keyscope::extract;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The oracle: classic ISODATA's reassignment, every frame to its nearest centre over all
// clusters (ties: the lower cluster), exactly as extract/src/isodata.cpp did before the window.
std::vector<int> exhaustive_reassignment(const ke::FrameDistance& distance, const std::vector<int>& cluster,
                                         const kb::ChannelMatrix& centres) {
  std::vector<int> next(cluster.size());
  for (std::size_t f = 0; f < cluster.size(); ++f) {
    int best = 0;
    double best_distance = kInfinity;
    for (int c = 0; c < centres.rows(); ++c) {
      const double d = distance(distance.row(static_cast<int>(f)), centres.row(c).data());
      if (d < best_distance) {
        best_distance = d;
        best = c;
      }
    }
    next[f] = best;
  }
  return next;
}

// The second oracle: the window's rule by brute force, the candidates of f collected from the
// labels of frames f-W .. f+W directly.
std::vector<int> brute_force_window(const ke::FrameDistance& distance, const std::vector<int>& cluster,
                                    const kb::ChannelMatrix& centres, int window) {
  const int n = static_cast<int>(cluster.size());
  std::vector<int> next(cluster.size());
  for (int f = 0; f < n; ++f) {
    std::set<int> candidates;
    for (int g = std::max(0, f - window); g <= std::min(n - 1, f + window); ++g)
      candidates.insert(cluster[static_cast<std::size_t>(g)]);
    int best = -1;
    double best_distance = kInfinity;
    for (int c : candidates) {  // ascending: strict < keeps the lower cluster on ties
      const double d = distance(distance.row(f), centres.row(c).data());
      if (d < best_distance) {
        best_distance = d;
        best = c;
      }
    }
    next[static_cast<std::size_t>(f)] = best;
  }
  return next;
}

ke::FrameDistance distance_of(const kb::MotionData& motion) {
  return ke::FrameDistance(motion, ke::hierarchy_weights(motion), ke::AngleDifference::Wrapped);
}

ke::Settings pose_settings(double window_seconds) {
  ke::Settings settings;
  settings.cluster_space = ke::ClusterSpace::Pose;
  settings.pose_window_seconds = window_seconds;
  return settings;
}

// Everything of two results that the clustering decides.
void expect_same_clustering(const ke::ExtractionResult& a, const ke::ExtractionResult& b) {
  EXPECT_EQ(a.keys, b.keys);
  EXPECT_EQ(a.cluster, b.cluster);
  ASSERT_EQ(a.iterations.size(), b.iterations.size());
  for (std::size_t i = 0; i < a.iterations.size(); ++i) {
    EXPECT_EQ(a.iterations[i].count_before, b.iterations[i].count_before) << i;
    EXPECT_EQ(a.iterations[i].count_after, b.iterations[i].count_after) << i;
    EXPECT_EQ(a.iterations[i].splits, b.iterations[i].splits) << i;
    EXPECT_EQ(a.iterations[i].merges, b.iterations[i].merges) << i;
  }
  EXPECT_EQ(a.centres, b.centres);
}

// A clip of held poses in the given order (pose indices of synthetic::pose_angle), each held
// `hold` frames, with cosine-eased transitions of `transition` frames between them.
kb::MotionData sequence_clip(const std::vector<int>& poses, int hold, int transition) {
  const int count = static_cast<int>(poses.size());
  const int frames = count * hold + (count - 1) * transition;
  kb::MotionData motion = ke::synthetic::chain_skeleton(4, frames);
  kb::ChannelMatrix& c = motion.channels;
  int f = 0;
  for (int p = 0; p < count; ++p) {
    for (int h = 0; h < hold; ++h, ++f)
      for (int k = 3; k < c.cols(); ++k) c(f, k) = ke::synthetic::pose_angle(poses[static_cast<std::size_t>(p)], k);
    if (p + 1 == count) break;
    for (int t = 1; t <= transition; ++t, ++f) {
      const double s = 0.5 - 0.5 * std::cos(3.14159265358979 * t / (transition + 1));
      for (int k = 3; k < c.cols(); ++k)
        c(f, k) = (1 - s) * ke::synthetic::pose_angle(poses[static_cast<std::size_t>(p)], k) +
                  s * ke::synthetic::pose_angle(poses[static_cast<std::size_t>(p + 1)], k);
    }
  }
  return motion;
}

kb::MotionData load_cmu(const std::string& name) { return keyscope::testing::load_cmu_motion(name); }

TEST(PoseWindow, SlidingWindowEqualsBruteForceOnRandomLabels) {
  const kb::MotionData motion = ke::synthetic::wavy_clip(400, 5);
  const ke::FrameDistance distance = distance_of(motion);
  std::mt19937 random(7);  // seeded: the same labels on every run
  for (int clusters : {1, 3, 17, 60}) {
    // Labels in runs of random length (as clusters come out of ISODATA), every cluster used.
    std::vector<int> label(400);
    std::uniform_int_distribution<int> pick(0, clusters - 1), run(1, 30);
    for (std::size_t f = 0; f < label.size();) {
      const int c = pick(random);
      for (int r = run(random); r > 0 && f < label.size(); --r) label[f++] = c;
    }
    for (int c = 0; c < clusters; ++c) label[static_cast<std::size_t>(c)] = c;
    kb::ChannelMatrix centres(clusters, distance.dimension());
    for (int c = 0; c < clusters; ++c) centres.row(c) = distance.features().row((c * 37) % 400);
    for (int window : {0, 1, 2, 7, 25, 120, 399, 400, 100000}) {
      const std::vector<int> next = kd::nearest_centre_in_window(distance, label, centres, window);
      EXPECT_EQ(next, brute_force_window(distance, label, centres, window))
          << clusters << " clusters, W = " << window;
      if (window >= 399) {
        EXPECT_EQ(next, exhaustive_reassignment(distance, label, centres)) << window;
      }
      if (window == 0) {
        EXPECT_EQ(next, label);  // no candidate but its own cluster
      }
    }
  }
}

TEST(PoseWindow, TiesGoToTheLowerCandidateAndFarClustersAreNoCandidates) {
  // Nine identical frames, three clusters of three frames with identical centres: every candidate
  // is at distance 0, so each frame takes the lowest cluster within W = 1 frame of it.
  kb::MotionData motion = ke::synthetic::chain_skeleton(2, 9);
  motion.channels.setConstant(10.0);
  const ke::FrameDistance distance = distance_of(motion);
  const std::vector<int> label{0, 0, 0, 1, 1, 1, 2, 2, 2};
  kb::ChannelMatrix centres(3, distance.dimension());
  for (int c = 0; c < 3; ++c) centres.row(c) = distance.features().row(0);
  EXPECT_EQ(kd::nearest_centre_in_window(distance, label, centres, 1),
            (std::vector<int>{0, 0, 0, 0, 1, 1, 1, 2, 2}));
  // All clusters as candidates: everything to cluster 0, as the exhaustive scan does.
  EXPECT_EQ(kd::nearest_centre_in_window(distance, label, centres, 8), std::vector<int>(9, 0));
  EXPECT_EQ(exhaustive_reassignment(distance, label, centres), std::vector<int>(9, 0));
}

TEST(PoseWindow, WindowInFramesFromSeconds) {
  ke::Settings settings;
  settings.pose_window_seconds = 0.5;
  EXPECT_EQ(kd::pose_window_frames(10000, 1.0 / 120.0, settings), 60);
  EXPECT_EQ(kd::pose_window_frames(10000, 1.0 / 100.0, settings), 50);
  EXPECT_EQ(kd::pose_window_frames(10000, 0.0, settings), 60);  // no frame time: the reference rate
  EXPECT_EQ(kd::pose_window_frames(40, 1.0 / 120.0, settings), 40);  // at most the clip
  settings.pose_window_seconds = 0.001;
  EXPECT_EQ(kd::pose_window_frames(10000, 1.0 / 120.0, settings), 1);  // at least the neighbours
  settings.pose_window_seconds = kInfinity;
  EXPECT_EQ(kd::pose_window_frames(10000, 1.0 / 120.0, settings), 10000);
  settings.pose_window_seconds = 1e300;
  EXPECT_EQ(kd::pose_window_frames(10000, 1.0 / 120.0, settings), 10000);
}

TEST(PoseWindow, ValidationNamesBadWindows) {
  for (double bad : {0.0, -0.5, -kInfinity, std::numeric_limits<double>::quiet_NaN()}) {
    ke::Settings settings = pose_settings(bad);
    const std::vector<std::string> problems = settings.validate();
    ASSERT_EQ(problems.size(), 1u) << bad;
    EXPECT_NE(problems[0].find("pose_window_seconds must be a number > 0"), std::string::npos) << problems[0];
    const kb::MotionData motion = ke::synthetic::wavy_clip(100, 3);
    EXPECT_THROW(ke::extract_isodata(motion, settings), std::invalid_argument) << bad;
  }
  for (double good : {0.001, 0.5, 30.0, kInfinity}) EXPECT_TRUE(pose_settings(good).validate().empty()) << good;
}

TEST(PoseWindow, AsLongAsTheClipItIsClassicIsodataOnSyntheticClips) {
  const kd::PoseReassignment oracle = exhaustive_reassignment;
  for (const kb::MotionData& motion :
       {ke::synthetic::wavy_clip(3000, 8), ke::synthetic::pose_clip(6, 60, 30).motion,
        sequence_clip({0, 1, 0, 2, 0, 1}, 80, 20)}) {
    const double clip_seconds = motion.frame_count() * motion.frame_time;
    for (double window : {clip_seconds, kInfinity}) {
      const ke::ExtractionResult windowed = ke::extract_isodata(motion, pose_settings(window));
      const ke::ExtractionResult classic = kd::extract_isodata(motion, pose_settings(window), oracle);
      expect_same_clustering(windowed, classic);
    }
    // Not vacuous: the reassignment ran (the pipeline called the oracle) ...
    int calls = 0;
    const kd::PoseReassignment counting = [&](const ke::FrameDistance& d, const std::vector<int>& c,
                                              const kb::ChannelMatrix& centres) {
      ++calls;
      return exhaustive_reassignment(d, c, centres);
    };
    (void)kd::extract_isodata(motion, pose_settings(kInfinity), counting);
    EXPECT_GT(calls, 0);
  }
  // ... and a window shorter than the clip's repetitions gives another clustering.
  const kb::MotionData repeated = sequence_clip({0, 1, 0, 2, 0, 1}, 80, 20);
  EXPECT_NE(ke::extract_isodata(repeated, pose_settings(0.5)).cluster,
            kd::extract_isodata(repeated, pose_settings(kInfinity), oracle).cluster);
}

TEST(PoseWindow, RunsModeIgnoresTheWindow) {
  const kb::MotionData motion = ke::synthetic::wavy_clip(3000, 8);
  ke::Settings a, b;
  a.pose_window_seconds = 0.01;
  b.pose_window_seconds = kInfinity;
  int calls = 0;
  const kd::PoseReassignment counting = [&](const ke::FrameDistance& d, const std::vector<int>& c,
                                            const kb::ChannelMatrix& centres) {
    ++calls;
    return exhaustive_reassignment(d, c, centres);
  };
  const ke::ExtractionResult first = kd::extract_isodata(motion, a, counting);
  EXPECT_EQ(calls, 0);
  expect_same_clustering(first, ke::extract_isodata(motion, b));
}

// The behaviour the window states: pose A held three times, far apart in time, with other poses
// between. Classic ISODATA (every cluster a candidate) gathers frames of the A holds into one
// cluster (and one key for them); with a window shorter than the gaps no cluster spans two A
// holds (the merge rule joins only clusters adjacent in frame order, and the A holds have B or C
// between them), and every A hold keeps a key of its own (at most a few transition frames off).
TEST(PoseWindow, RepeatedPoseFarApartInTime) {
  const int hold = 80, transition = 20;
  const kb::MotionData motion = sequence_clip({0, 1, 0, 2, 0}, hold, transition);
  std::vector<std::pair<int, int>> a_holds;  // [first, last] of each hold of pose 0
  for (int p : {0, 2, 4}) a_holds.emplace_back(p * (hold + transition), p * (hold + transition) + hold - 1);
  const auto a_holds_in_cluster = [&](const ke::ExtractionResult& result, int cluster) {
    int holds = 0;
    for (const auto& [first, last] : a_holds) {
      bool member = false;
      for (int f = first; f <= last; ++f) member = member || result.cluster[static_cast<std::size_t>(f)] == cluster;
      holds += member ? 1 : 0;
    }
    return holds;
  };
  const ke::ExtractionResult classic = ke::extract_isodata(motion, pose_settings(kInfinity));
  int most = 0;
  for (int c = 0; c < static_cast<int>(classic.clusters.size()); ++c) most = std::max(most, a_holds_in_cluster(classic, c));
  EXPECT_EQ(most, 3) << "classic ISODATA joins the repeated pose across time";

  // The gaps between A holds are 2 * (hold + transition) - hold = 120 frames = 1 s: W = 0.5 s.
  const ke::ExtractionResult windowed = ke::extract_isodata(motion, pose_settings(0.5));
  for (int c = 0; c < static_cast<int>(windowed.clusters.size()); ++c)
    EXPECT_LE(a_holds_in_cluster(windowed, c), 1) << "cluster " << c << " spans two A holds";
  for (const auto& [first, last] : a_holds) {
    const bool keyed = std::any_of(windowed.keys.begin(), windowed.keys.end(),
                                   [&](int k) { return k >= first - 5 && k <= last + 5; });
    EXPECT_TRUE(keyed) << "no key in the A hold " << first << ".." << last;
  }
}

class CmuPoseWindow : public ::testing::TestWithParam<const char*> {};

// (01_03, the longest, is left out: classic ISODATA takes seconds there.)
class CmuPoseWindowShort : public ::testing::TestWithParam<const char*> {};

TEST_P(CmuPoseWindowShort, AsLongAsTheClipItIsClassicIsodata) {
  const kb::MotionData motion = load_cmu(GetParam());
  ASSERT_GT(motion.frame_count(), 1000);
  ke::Settings settings = pose_settings(kInfinity);
  settings.skip_leading_frames = ke::leading_tpose_frames(motion);
  const kd::PoseReassignment oracle = exhaustive_reassignment;
  const ke::ExtractionResult classic = kd::extract_isodata(motion, settings, oracle);
  settings.pose_window_seconds = motion.frame_count() * motion.frame_time;  // W = N frames
  expect_same_clustering(ke::extract_isodata(motion, settings), classic);
}

TEST_P(CmuPoseWindow, DefaultWindowIsDeterministicAndInTheBand) {
  const kb::MotionData motion = load_cmu(GetParam());
  ke::Settings settings;
  settings.cluster_space = ke::ClusterSpace::Pose;
  settings.skip_leading_frames = ke::leading_tpose_frames(motion);
  const ke::ExtractionResult first = ke::extract_isodata(motion, settings);
  expect_same_clustering(first, ke::extract_isodata(motion, settings));
  const auto count = static_cast<int>(first.keys.size());
  EXPECT_GE(count, first.K / 2 + 2);
  EXPECT_LE(count, 2 * first.K + 2 + settings.skip_leading_frames);
  // Every final cluster is non-empty and every frame (but a skipped one) in one.
  for (std::size_t f = static_cast<std::size_t>(settings.skip_leading_frames); f < first.cluster.size(); ++f) {
    ASSERT_GE(first.cluster[f], 0);
    ASSERT_LT(first.cluster[f], static_cast<int>(first.clusters.size()));
  }
}

INSTANTIATE_TEST_SUITE_P(Clips, CmuPoseWindowShort, ::testing::Values("01_01.bvh", "Boxing_Toes.bvh"),
                         [](const auto& clip) {
                           std::string name = clip.param;
                           return name.substr(0, name.find('.'));
                         });
INSTANTIATE_TEST_SUITE_P(Clips, CmuPoseWindow, ::testing::Values("01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"),
                         [](const auto& clip) {
                           std::string name = clip.param;
                           return name.substr(0, name.find('.'));
                         });

}  // namespace
