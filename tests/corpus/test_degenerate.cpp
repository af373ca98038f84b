// Degenerate motion: every key method of the registry (extract/methods.hpp, so a method added
// later is covered too) and the paper's pipeline on 0 to 3 frames, constant clips, duplicated
// frames, clips without rotation channels and huge values (up to the largest a BVH file may
// hold) give a defined result: valid keys, finite numbers, no NaN anywhere.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "../extract/synthetic.hpp"
#include "keyscope/base/motion_data.hpp"
#include "keyscope/extract/error.hpp"
#include "keyscope/extract/isodata.hpp"
#include "keyscope/extract/methods.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/extract/settings.hpp"

namespace keyscope::extract {
namespace {

// A root with XYZ position and ZXY rotation, and two child joints with ZXY rotation: 12 columns.
base::MotionData skeleton(int frames) { return synthetic::chain_skeleton(3, frames); }

base::MotionData filled(int frames, const std::function<double(int, int)>& value) {
  base::MotionData motion = skeleton(frames);
  for (int f = 0; f < frames; ++f)
    for (int c = 0; c < 12; ++c) motion.channels(f, c) = value(f, c);
  return motion;
}

struct Case {
  std::string name;
  base::MotionData motion;
};

std::vector<Case> degenerate_cases() {
  std::vector<Case> cases;
  auto wave = [](int f, int c) { return 30.0 * std::sin(0.3 * f + c); };
  for (int frames = 0; frames <= 3; ++frames) {
    cases.push_back({std::to_string(frames) + " frames", filled(frames, wave)});
  }
  cases.push_back({"constant 100 frames", filled(100, [](int, int c) { return 10.0 * c; })});
  cases.push_back({"all zero 60 frames", filled(60, [](int, int) { return 0.0; })});
  cases.push_back({"every frame twice", filled(120, [&](int f, int c) { return wave(f / 2, c); })});
  cases.push_back({"runs of 30 equal frames",
                   filled(150, [](int f, int c) { return 45.0 * (f / 30) + c; })});
  cases.push_back({"two poses alternating", filled(80, [](int f, int c) { return f % 2 ? c : -c; })});
  cases.push_back({"huge 1e300", filled(50, [](int f, int c) { return (f % 3 - 1) * 1e300 + c; })});
  cases.push_back({"largest double",
                   filled(40, [](int f, int c) {
                     return ((f + c) % 2 ? 1 : -1) * std::numeric_limits<double>::max();
                   })});
  cases.push_back({"tiny subnormal", filled(50, [](int f, int c) { return (f + c) * 5e-324; })});
  cases.push_back({"huge root translation only",
                   filled(60, [](int f, int c) { return c < 3 ? f * 1e200 : 0.0; })});
  // No rotation channels at all: Eq. 1 has nothing to sum.
  base::MotionData positions;
  positions.channels = base::ChannelMatrix::Zero(30, 3);
  for (int f = 0; f < 30; ++f) positions.channels(f, 1) = f;
  base::JointChannels root;
  root.name = "root";
  root.position_column = {0, 1, 2};
  positions.joints.push_back(root);
  cases.push_back({"positions only", positions});
  // Frames but no channels (a BVH whose joints all have CHANNELS 0).
  base::MotionData empty;
  empty.channels = base::ChannelMatrix::Zero(25, 0);
  base::JointChannels still;
  still.name = "still";
  empty.joints.push_back(still);
  cases.push_back({"no channels", empty});
  return cases;
}

std::vector<Settings> setting_variants() {
  std::vector<Settings> variants(4);
  variants[1].angle_difference = AngleDifference::Raw;
  variants[1].dispersion = Dispersion::Printed;
  variants[2].cluster_space = ClusterSpace::Pose;
  variants[2].initial_classes = InitialClasses::AdjacentCut;
  variants[3].weights = WeightScheme::Equal;
  variants[3].threshold_update = ThresholdUpdate::Static;
  variants[3].rate_scaling = RateScaling::PerFrame;
  return variants;
}

void expect_valid_keys(const base::KeySet& keys, int frames) {
  EXPECT_NO_THROW(check_key_set(keys, frames));
  EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end()));
  EXPECT_EQ(std::adjacent_find(keys.begin(), keys.end()), keys.end());
  for (int key : keys) {
    EXPECT_GE(key, 0);
    EXPECT_LT(key, frames);
  }
  if (frames > 0) {
    EXPECT_FALSE(keys.empty());
  }
}

bool no_nan(const std::vector<double>& values) {
  return std::none_of(values.begin(), values.end(), [](double v) { return std::isnan(v); });
}

// Reconstruction from the keys, and Eq. 7 on it: a number or -infinity (exact), never NaN.
void expect_reconstruction_defined(const base::MotionData& motion, const base::KeySet& keys) {
  for (auto interpolation : {Interpolation::Linear, Interpolation::Slerp}) {
    SCOPED_TRACE(std::string(to_string(interpolation)));
    const base::ChannelMatrix rebuilt = reconstruct(motion, keys, interpolation);
    ASSERT_EQ(rebuilt.rows(), motion.channels.rows());
    ASSERT_EQ(rebuilt.cols(), motion.channels.cols());
    EXPECT_FALSE(rebuilt.hasNaN());
    // Keys are copied exactly.
    for (int key : keys) EXPECT_TRUE(rebuilt.row(key) == motion.channels.row(key)) << key;
    const ChannelError error = rotation_channel_error(motion, rebuilt);
    EXPECT_FALSE(std::isnan(error.eq7));
    EXPECT_TRUE(no_nan(error.per_frame));
  }
}

TEST(Degenerate, PaperPipelineGivesDefinedResults) {
  for (const Case& c : degenerate_cases()) {
    const auto variants = setting_variants();
    for (std::size_t v = 0; v < variants.size(); ++v) {
      SCOPED_TRACE(c.name + ", settings variant " + std::to_string(v));
      const int frames = c.motion.frame_count();
      ExtractionResult result;
      ASSERT_NO_THROW(result = extract_isodata(c.motion, variants[v]));
      EXPECT_EQ(result.frame_count, frames);
      expect_valid_keys(result.keys, frames);
      if (frames > 0) {
        EXPECT_EQ(result.keys.front(), 0);
        EXPECT_EQ(result.keys.back(), frames - 1);
      }
      EXPECT_EQ(result.cluster.size(), static_cast<std::size_t>(frames));
      EXPECT_TRUE(no_nan(result.dif));
      EXPECT_TRUE(no_nan(result.joint_weights));
      EXPECT_FALSE(std::isnan(result.O_s));
      EXPECT_FALSE(std::isnan(result.O_c));
      EXPECT_FALSE(result.centres.hasNaN());
      for (const auto& cluster : result.clusters) {
        EXPECT_FALSE(std::isnan(cluster.dispersion));
        EXPECT_GE(cluster.key_frame, 0);
        EXPECT_LT(cluster.key_frame, std::max(frames, 1));
      }
      expect_reconstruction_defined(c.motion, result.keys);
    }
  }
}

// Same input, same keys: no dependence on anything but the input (run twice).
TEST(Degenerate, PaperPipelineIsDeterministicOnDegenerateInput) {
  for (const Case& c : degenerate_cases()) {
    SCOPED_TRACE(c.name);
    EXPECT_EQ(extract_isodata(c.motion, Settings{}).keys, extract_isodata(c.motion, Settings{}).keys);
  }
}

TEST(Degenerate, EveryKeyMethodGivesValidKeysAtEveryCount) {
  ASSERT_FALSE(key_methods().empty());
  for (const KeyMethod& method : key_methods()) {
    for (const Case& c : degenerate_cases()) {
      const int frames = c.motion.frame_count();
      for (int count : {0, 1, 2, 3, 5, frames, frames + 7}) {
        SCOPED_TRACE(std::string(method.name) + ", " + c.name + ", count " + std::to_string(count));
        base::KeySet keys;
        ASSERT_NO_THROW(keys = method.select(c.motion, Settings{}, count));
        expect_valid_keys(keys, frames);
        if (method.honours_key_count && count > 0) {
          // Exactly the asked count, clamped to [min(2, N), N] (methods.hpp).
          const int expected = std::clamp(count, std::min(2, frames), frames);
          EXPECT_EQ(static_cast<int>(keys.size()), expected);
        }
        expect_reconstruction_defined(c.motion, keys);
      }
    }
  }
}

// k-means on a clip whose channels are all constant (no feature columns left): the asked count,
// spread evenly (fuzz_extract found the featureless path offsetting a null pointer; its input is
// tests/fuzz/seeds/extract/crash-kmeans-no-columns.bin, replayed in CI under UBSan).
TEST(Degenerate, KMeansOnAFeaturelessClipSpreadsTheAskedCount) {
  const KeyMethod* kmeans = find_key_method("kmeans");
  ASSERT_NE(kmeans, nullptr);
  const base::MotionData constant = filled(101, [](int, int c) { return 3.0 * c; });
  EXPECT_EQ(kmeans->select(constant, Settings{}, 5), (base::KeySet{0, 25, 50, 75, 100}));
  EXPECT_EQ(kmeans->select(constant, Settings{}, 101).size(), 101u);
}

// Every method at every count from 2 to N on rough motion of large magnitude (int16 noise times
// 1e5, the kind of input on which fuzz_extract found the pruned optimum losing every path to
// rounding and returning frame -1; that input, tests/fuzz/seeds/extract/crash-optimal-pruned-path.bin,
// is replayed under ASan by scripts/fuzz.sh).
TEST(Degenerate, EveryMethodAtEveryCountOnLargeRoughMotion) {
  unsigned state = 12345;
  auto noise = [&state](int, int) {
    state = state * 1103515245u + 12345u;
    return static_cast<double>(static_cast<std::int16_t>(state >> 16)) * 1e5;
  };
  const base::MotionData rough = filled(101, noise);
  for (const KeyMethod& method : key_methods()) {
    for (int count = 2; count <= rough.frame_count(); ++count) {
      SCOPED_TRACE(std::string(method.name) + ", count " + std::to_string(count));
      base::KeySet keys;
      ASSERT_NO_THROW(keys = method.select(rough, Settings{}, count));
      ASSERT_NO_THROW(check_key_set(keys, rough.frame_count()));
      if (method.honours_key_count) {
        ASSERT_EQ(static_cast<int>(keys.size()), count);
      }
    }
  }
}

}  // namespace
}  // namespace keyscope::extract
