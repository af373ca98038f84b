// The extraction's pieces on a WorkerPool (base/parallel.hpp; the pool's own tests are in
// tests/base): the pipeline's whole result on N threads bit for bit the one-thread result on
// the real CMU clips, in both cluster spaces and with the dynamic thresholds, and likewise the
// errors and the reconstruction.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "cmu_motion.hpp"
#include "keyscope/base/parallel.hpp"
#include "keyscope/extract/error.hpp"
#include "keyscope/extract/isodata.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/forward_kinematics.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

void expect_identical(const ke::ExtractionResult& a, const ke::ExtractionResult& b, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.keys, b.keys);
  EXPECT_EQ(a.cluster, b.cluster);
  EXPECT_EQ(a.initial_class, b.initial_class);
  EXPECT_TRUE(same_bits(a.dif, b.dif));
  EXPECT_TRUE(same_bits(a.threshold.curve, b.threshold.curve));
  EXPECT_EQ(a.threshold.order, b.threshold.order);
  EXPECT_TRUE(same_bits(a.threshold.D_T, b.threshold.D_T));
  EXPECT_TRUE(same_bits(a.O_s, b.O_s));
  ASSERT_EQ(a.iterations.size(), b.iterations.size());
  for (std::size_t i = 0; i < a.iterations.size(); ++i) {
    EXPECT_EQ(a.iterations[i].count_after, b.iterations[i].count_after) << "iteration " << i;
    EXPECT_EQ(a.iterations[i].merges, b.iterations[i].merges) << "iteration " << i;
    EXPECT_EQ(a.iterations[i].splits, b.iterations[i].splits) << "iteration " << i;
    EXPECT_TRUE(same_bits(a.iterations[i].O_s, b.iterations[i].O_s)) << "iteration " << i;
    EXPECT_TRUE(same_bits(a.iterations[i].O_c, b.iterations[i].O_c)) << "iteration " << i;
  }
  ASSERT_EQ(a.clusters.size(), b.clusters.size());
  for (std::size_t c = 0; c < a.clusters.size(); ++c) {
    EXPECT_EQ(a.clusters[c].key_frame, b.clusters[c].key_frame) << "cluster " << c;
    EXPECT_EQ(a.clusters[c].first_frame, b.clusters[c].first_frame) << "cluster " << c;
    EXPECT_EQ(a.clusters[c].size, b.clusters[c].size) << "cluster " << c;
    EXPECT_TRUE(same_bits(a.clusters[c].dispersion, b.clusters[c].dispersion)) << "cluster " << c;
  }
  ASSERT_EQ(a.centres.rows(), b.centres.rows());
  ASSERT_EQ(a.centres.cols(), b.centres.cols());
  EXPECT_EQ(std::memcmp(a.centres.data(), b.centres.data(), static_cast<std::size_t>(a.centres.size()) * sizeof(double)), 0);
}

TEST(IsodataOnWorkers, EveryThreadCountGivesTheOneThreadResultOnCmuClips) {
  std::vector<std::pair<std::string, ke::Settings>> settings;
  settings.emplace_back("default", ke::Settings{});
  ke::Settings pose;
  pose.cluster_space = ke::ClusterSpace::Pose;
  settings.emplace_back("pose", pose);
  ke::Settings dynamic;
  dynamic.threshold_update = ke::ThresholdUpdate::Dynamic;
  dynamic.weights = ke::WeightScheme::Equal;
  settings.emplace_back("dynamic, equal weights", dynamic);
  ke::Settings band;  // many iterations and the band's splits
  band.max_merges_per_iteration = 3;
  band.max_iterations = 40;
  settings.emplace_back("L = 3, I = 40", band);
  ke::Settings rotation;  // Eq. 1's rotation reading, in runs and in pose space
  rotation.distance = ke::FrameMetric::Rotation;
  settings.emplace_back("rotation distance", rotation);
  rotation.cluster_space = ke::ClusterSpace::Pose;
  settings.emplace_back("rotation distance, pose", rotation);
  kb::WorkerPool one(1), two(2), three(3);
  for (const char* name : {"01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"}) {
    const kb::MotionData motion = keyscope::testing::load_cmu_motion(name);
    ASSERT_GT(motion.frame_count(), 1000) << name;
    for (auto [label, s] : settings) {
      s.skip_leading_frames = ke::leading_tpose_frames(motion);
      const ke::ExtractionResult alone = ke::extract_isodata(motion, s);
      ASSERT_GT(alone.keys.size(), 10u) << name << " " << label;
      const auto features = ke::isodata_features(motion, s);
      for (kb::WorkerPool* pool : {&one, &two, &three}) {
        // Twice on the same pool: a pool reused from one weight change to the next.
        for (int run = 0; run < 2; ++run)
          expect_identical(alone, ke::extract_isodata(motion, s, features, pool),
                           std::string(name) + " " + label + ", " + std::to_string(pool->threads()) + " threads");
      }
    }
  }
}

// Eq. 7 and the position error with the frames on a pool: the one-thread numbers, bit for bit
// (every per-frame and per-joint entry and the totals), for a reconstruction of a CMU clip.
TEST(ErrorsOnWorkers, EveryThreadCountGivesTheOneThreadErrorsOnCmuClips) {
  for (const char* name : {"01_03.bvh", "Boxing_Toes.bvh"}) {
    const auto read = keyscope::motion::read_bvh_file(std::string(KEYSCOPE_CMU_DIR) + "/" + name);
    ASSERT_TRUE(read.ok()) << name;
    const kb::MotionData motion = keyscope::motion::to_motion_data(*read.clip);
    ke::Settings s;
    s.skip_leading_frames = ke::leading_tpose_frames(motion);
    const kb::KeySet keys = ke::extract_isodata(motion, s).keys;
    const kb::ChannelMatrix rebuilt = ke::reconstruct(motion, keys, ke::Interpolation::Linear);
    keyscope::motion::Clip rebuilt_clip = *read.clip;
    rebuilt_clip.values.assign(rebuilt.data(), rebuilt.data() + rebuilt.size());
    const keyscope::motion::PositionMatrix original = keyscope::motion::world_positions_all_frames(*read.clip);
    const keyscope::motion::PositionMatrix positions = keyscope::motion::world_positions_all_frames(rebuilt_clip);
    const ke::ChannelError eq7 = ke::rotation_channel_error(motion, rebuilt);
    const ke::PositionError position = ke::position_error(original, positions, 2.5);
    ASSERT_GT(eq7.sum_squared, 0.0);
    ASSERT_GT(position.mean, 0.0);
    kb::WorkerPool one(1), two(2), three(3);
    for (kb::WorkerPool* pool : {&one, &two, &three}) {
      SCOPED_TRACE(std::string(name) + ", " + std::to_string(pool->threads()) + " threads");
      const ke::ChannelError eq7_on_pool = ke::rotation_channel_error(motion, rebuilt, pool);
      EXPECT_TRUE(same_bits(eq7.eq7, eq7_on_pool.eq7));
      EXPECT_TRUE(same_bits(eq7.sum_squared, eq7_on_pool.sum_squared));
      EXPECT_TRUE(same_bits(eq7.per_frame, eq7_on_pool.per_frame));
      EXPECT_EQ(eq7.columns, eq7_on_pool.columns);
      const ke::PositionError on_pool = ke::position_error(original, positions, 2.5, pool);
      EXPECT_TRUE(same_bits(position.mean, on_pool.mean));
      EXPECT_TRUE(same_bits(position.max, on_pool.max));
      EXPECT_TRUE(same_bits(position.per_frame_mean, on_pool.per_frame_mean));
      EXPECT_TRUE(same_bits(position.per_frame_max, on_pool.per_frame_max));
      EXPECT_TRUE(same_bits(position.per_joint_mean, on_pool.per_joint_mean));
      EXPECT_TRUE(same_bits(position.per_joint_max, on_pool.per_joint_max));
    }
  }
}

// The reconstruction with its segments on a pool: the one-thread matrix bit for bit, linear and
// slerp, for ISODATA's keys and for keys with long segments.
TEST(ReconstructOnWorkers, EveryThreadCountGivesTheOneThreadMatrixOnCmuClips) {
  kb::WorkerPool one(1), two(2), three(3);
  for (const char* name : {"01_01.bvh", "Boxing_Toes.bvh"}) {
    const kb::MotionData motion = keyscope::testing::load_cmu_motion(name);
    ke::Settings s;
    s.skip_leading_frames = ke::leading_tpose_frames(motion);
    kb::KeySet sparse;
    for (int f = 5; f < motion.frame_count(); f += 301) sparse.push_back(f);
    for (const kb::KeySet& keys : {ke::extract_isodata(motion, s).keys, sparse}) {
      for (const auto interpolation : {ke::Interpolation::Linear, ke::Interpolation::Slerp}) {
        const kb::ChannelMatrix alone = ke::reconstruct(motion, keys, interpolation);
        for (kb::WorkerPool* pool : {static_cast<kb::WorkerPool*>(nullptr), &one, &two, &three}) {
          const kb::ChannelMatrix on_pool = ke::reconstruct(motion, keys, interpolation, pool);
          ASSERT_EQ(on_pool.rows(), alone.rows());
          ASSERT_EQ(on_pool.cols(), alone.cols());
          EXPECT_EQ(std::memcmp(on_pool.data(), alone.data(), static_cast<std::size_t>(alone.size()) * sizeof(double)), 0)
              << name << ", " << keys.size() << " keys, " << ke::to_string(interpolation) << ", "
              << (pool != nullptr ? pool->threads() : 0) << " threads";
        }
      }
    }
  }
}

}  // namespace
