// The viewer's state logic against test doubles of the loader and the extractor: what each user
// action does to the clip, the request and the key diff. (test_viewer_library.cpp runs the same
// state on the real reader and extraction library.)
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "viewer/viewer_state.hpp"

namespace kv = keyscope::viewer;

namespace {

std::shared_ptr<const kv::LoadedClip> make_clip(const std::string& path, int frames, int joints) {
  auto clip = std::make_shared<kv::LoadedClip>();
  clip->path = path;
  clip->name = path;
  clip->motion.channels = keyscope::base::ChannelMatrix::Zero(frames, 3 * joints);
  for (int j = 0; j < joints; ++j) {
    keyscope::base::JointChannels joint;
    joint.name = "joint" + std::to_string(j);
    joint.parent = j - 1;
    joint.rotation_column = {3 * j, 3 * j + 1, 3 * j + 2};
    joint.rotation_count = 3;
    clip->motion.joints.push_back(joint);
    clip->point_names.push_back(joint.name);
    clip->point_parents.push_back(j - 1);
    clip->point_joint.push_back(j);
  }
  clip->positions = kv::PositionMatrix::Zero(frames, 3 * joints);
  return clip;
}

// Loads "a.bvh" (40 frames) and "b.bvh" (60 frames); every other path fails with a reader-like
// message.
kv::LoadResult fake_load(const std::string& path) {
  if (path == "a.bvh") return {make_clip(path, 40, 3), ""};
  if (path == "b.bvh") return {make_clip(path, 60, 4), ""};
  return {nullptr, path + ":3:5: expected '{', found 'OFFSET'"};
}

// Keys every 10 frames while joint 0 weighs more than one half, every 15 otherwise; records how
// often and with what it was called.
struct RecordingExtractor {
  std::shared_ptr<std::vector<kv::ExtractionRequest>> calls =
      std::make_shared<std::vector<kv::ExtractionRequest>>();

  kv::Extractor make() const {
    kv::Extractor extractor;
    extractor.methods = {"isodata", "uniform"};
    auto log = calls;
    extractor.run = [log](const kv::LoadedClip& clip, const kv::ExtractionRequest& request,
                          const kv::ExtractionView*) {
      log->push_back(request);
      kv::ExtractionView view;
      view.method = request.method;
      const int step = request.joint_weights.at(0) > 0.5 ? 10 : 15;
      for (int f = 0; f < clip.frame_count(); f += step) view.keys.push_back(f);
      if (view.keys.back() != clip.frame_count() - 1) view.keys.push_back(clip.frame_count() - 1);
      for (std::size_t k = 0; k + 1 < view.keys.size(); ++k)
        view.clusters.push_back({view.keys[k], view.keys[k + 1] - 1,
                                 view.keys[k + 1] - view.keys[k], view.keys[k], 1.0});
      return view;
    };
    extractor.preset_weights = [](const kv::LoadedClip& clip, kv::WeightPreset preset) {
      const auto n = clip.motion.joints.size();
      std::vector<double> weights(n, 1.0);
      if (preset == kv::WeightPreset::Hierarchy)
        for (std::size_t j = 0; j < n; ++j) weights[j] = double(n - j) / double(n);
      return weights;
    };
    return extractor;
  }
};

}  // namespace

TEST(ViewerState, OpeningAClipRunsTheExtractionOnce) {
  RecordingExtractor recorder;
  kv::ViewerState state(fake_load, recorder.make());
  ASSERT_TRUE(state.open("a.bvh"));
  EXPECT_EQ(state.clip()->path, "a.bvh");
  EXPECT_EQ(state.playback().frame_count(), 40);
  EXPECT_EQ(recorder.calls->size(), 1u);
  EXPECT_EQ(state.extraction().keys, (keyscope::base::KeySet{0, 10, 20, 30, 39}));
  // A fresh clip marks nothing as added or removed.
  EXPECT_TRUE(state.added_keys().empty());
  EXPECT_TRUE(state.removed_keys().empty());
  EXPECT_EQ(state.request().joint_weights.size(), 3u);
}

TEST(ViewerState, ABadFileKeepsTheCurrentClipAndShowsTheError) {
  RecordingExtractor recorder;
  kv::ViewerState state(fake_load, recorder.make());
  ASSERT_TRUE(state.open("a.bvh"));
  state.playback().seek(17);
  const auto keys_before = state.extraction().keys;

  EXPECT_FALSE(state.open("broken.bvh"));
  EXPECT_EQ(state.clip()->path, "a.bvh");
  EXPECT_EQ(state.frame(), 17);
  EXPECT_EQ(state.extraction().keys, keys_before);
  EXPECT_EQ(state.load_error(), "broken.bvh:3:5: expected '{', found 'OFFSET'");
  EXPECT_EQ(recorder.calls->size(), 1u);  // nothing re-ran

  // The next good file clears the error and replaces the clip.
  ASSERT_TRUE(state.open("b.bvh"));
  EXPECT_TRUE(state.load_error().empty());
  EXPECT_EQ(state.clip()->path, "b.bvh");
  EXPECT_EQ(state.frame(), 0);
  EXPECT_EQ(state.request().joint_weights.size(), 4u);
}

TEST(ViewerState, ABadFirstFileLeavesNoClip) {
  RecordingExtractor recorder;
  kv::ViewerState state(fake_load, recorder.make());
  EXPECT_FALSE(state.open("missing.bvh"));
  EXPECT_FALSE(state.has_clip());
  EXPECT_FALSE(state.load_error().empty());
  EXPECT_TRUE(recorder.calls->empty());
}

TEST(ViewerState, AWeightChangeRerunsAtOnceAndMarksAddedAndRemovedKeys) {
  RecordingExtractor recorder;
  kv::ViewerState state(fake_load, recorder.make());
  ASSERT_TRUE(state.open("a.bvh"));  // hierarchy: joint 0 weighs 1 -> every 10
  state.set_joint_weight(0, 0.2);    // -> every 15: 0 15 30 39
  EXPECT_EQ(recorder.calls->size(), 2u);
  EXPECT_DOUBLE_EQ(recorder.calls->back().joint_weights[0], 0.2);
  EXPECT_EQ(state.weight_preset(), kv::WeightPreset::Custom);
  EXPECT_EQ(state.extraction().keys, (keyscope::base::KeySet{0, 15, 30, 39}));
  EXPECT_EQ(state.added_keys(), (keyscope::base::KeySet{15}));
  EXPECT_EQ(state.removed_keys(), (keyscope::base::KeySet{10, 20}));

  // The same value again is no change: no run, the diff stays that of the last change.
  state.set_joint_weight(0, 0.2);
  EXPECT_EQ(recorder.calls->size(), 2u);
  EXPECT_EQ(state.added_keys(), (keyscope::base::KeySet{15}));

  // A preset is a change too; back to every 10.
  state.apply_weight_preset(kv::WeightPreset::Equal);
  EXPECT_EQ(recorder.calls->size(), 3u);
  EXPECT_EQ(state.weight_preset(), kv::WeightPreset::Equal);
  EXPECT_EQ(state.added_keys(), (keyscope::base::KeySet{10, 20}));
  EXPECT_EQ(state.removed_keys(), (keyscope::base::KeySet{15}));
}

TEST(ViewerState, WeightsAreClampedAndOutOfRangeJointsIgnored) {
  RecordingExtractor recorder;
  kv::ViewerState state(fake_load, recorder.make());
  ASSERT_TRUE(state.open("a.bvh"));
  state.set_joint_weight(1, 7.0);
  EXPECT_DOUBLE_EQ(state.request().joint_weights[1], 1.0);
  const auto runs = recorder.calls->size();
  state.set_joint_weight(99, 0.5);
  state.set_joint_weight(-1, 0.5);
  EXPECT_EQ(recorder.calls->size(), runs);
}

TEST(ViewerState, MethodAndSettingsChangesRerun) {
  RecordingExtractor recorder;
  kv::ViewerState state(fake_load, recorder.make());
  ASSERT_TRUE(state.open("a.bvh"));
  state.set_method("uniform");
  EXPECT_EQ(recorder.calls->back().method, "uniform");
  state.set_method("no-such-method");
  EXPECT_EQ(state.request().method, "uniform");
  state.set_key_count(12);
  EXPECT_EQ(recorder.calls->back().keys, 12);
  namespace kx = keyscope::extract;
  state.set_interpolation(kx::Interpolation::Slerp);
  EXPECT_EQ(recorder.calls->back().interpolation, kx::Interpolation::Slerp);
  state.set_angle_difference(kx::AngleDifference::Raw);
  EXPECT_EQ(recorder.calls->back().angle_difference, kx::AngleDifference::Raw);
  state.set_cluster_space(kx::ClusterSpace::Pose);
  EXPECT_EQ(recorder.calls->back().cluster_space, kx::ClusterSpace::Pose);
  state.set_distance(kx::FrameMetric::Rotation);
  EXPECT_EQ(recorder.calls->back().distance, kx::FrameMetric::Rotation);
  const auto runs = recorder.calls->size();
  state.set_distance(kx::FrameMetric::Rotation);  // no change: no run
  EXPECT_EQ(recorder.calls->size(), runs);
  EXPECT_EQ(recorder.calls->size(), 7u);
}

TEST(ViewerState, ClusterSelectionAndKeyJumps) {
  RecordingExtractor recorder;
  kv::ViewerState state(fake_load, recorder.make());
  ASSERT_TRUE(state.open("a.bvh"));
  state.select_cluster(2);
  EXPECT_EQ(state.selected_cluster(), 2);
  state.select_cluster(50);
  EXPECT_EQ(state.selected_cluster(), -1);

  state.jump_to_key(3);
  EXPECT_EQ(state.frame(), 30);
  state.jump_to_adjacent_key(+1);
  EXPECT_EQ(state.frame(), 39);
  state.jump_to_adjacent_key(+1);  // no key after the last
  EXPECT_EQ(state.frame(), 39);
  state.playback().seek(25);
  state.jump_to_adjacent_key(-1);
  EXPECT_EQ(state.frame(), 20);
}

TEST(KeyDifference, IsTheSortedSetDifference) {
  EXPECT_EQ(kv::key_difference({0, 3, 5, 9}, {0, 5, 7}), (keyscope::base::KeySet{3, 9}));
  EXPECT_TRUE(kv::key_difference({}, {1, 2}).empty());
}

TEST(ViewerState, AnErrorBudgetReplacesMethodAndCountAndRunsOnce) {
  RecordingExtractor recorder;
  kv::ViewerState state(fake_load, recorder.make());
  ASSERT_TRUE(state.open("a.bvh"));
  const std::size_t before = recorder.calls->size();
  state.set_error_budget(2.0, false);
  ASSERT_EQ(recorder.calls->size(), before + 1);
  EXPECT_DOUBLE_EQ(recorder.calls->back().max_error, 2.0);
  EXPECT_FALSE(recorder.calls->back().max_error_degrees);
  state.set_error_budget(2.0, false);  // the same budget: nothing to run
  EXPECT_EQ(recorder.calls->size(), before + 1);
  state.set_error_budget(2.0, true);  // the same number in degrees is another budget
  ASSERT_EQ(recorder.calls->size(), before + 2);
  EXPECT_TRUE(recorder.calls->back().max_error_degrees);
  state.set_error_budget(0.0, true);  // off: the method and its count again
  ASSERT_EQ(recorder.calls->size(), before + 3);
  EXPECT_EQ(recorder.calls->back().max_error, 0.0);
  state.set_error_budget(-1.0, false);  // not a budget: stays off, nothing runs
  state.set_error_budget(std::nan(""), false);
  EXPECT_EQ(recorder.calls->size(), before + 3);
  EXPECT_EQ(state.request().max_error, 0.0);
}

TEST(ViewerState, TheComparisonRunsOnDemandAtTheShownCountAndThenGoesStale) {
  RecordingExtractor recorder;
  kv::Extractor extractor = recorder.make();
  auto counts = std::make_shared<std::vector<int>>();
  extractor.compare = [counts](const kv::LoadedClip&, const kv::ExtractionRequest&, int key_count) {
    counts->push_back(key_count);
    kv::MethodComparison row;
    row.method = "uniform";
    row.keys = key_count;
    return std::vector<kv::MethodComparison>{row};
  };
  kv::ViewerState state(fake_load, extractor);
  ASSERT_TRUE(state.open("a.bvh"));  // keys every 10 frames of 40: 0 10 20 30 39
  EXPECT_TRUE(counts->empty()) << "the comparison must not run by itself (it is slow)";
  EXPECT_FALSE(state.comparison_current());
  state.compare_methods();
  ASSERT_EQ(*counts, std::vector<int>{5});
  EXPECT_TRUE(state.comparison_current());
  EXPECT_EQ(state.comparison_key_count(), 5);
  ASSERT_EQ(state.comparison().size(), 1u);
  state.set_joint_weight(0, 0.1);  // keys every 15 frames now: 0 15 30 39
  EXPECT_EQ(counts->size(), 1u) << "a weight change must not re-run the comparison";
  EXPECT_FALSE(state.comparison_current());
  EXPECT_EQ(state.comparison().size(), 1u);  // the old figures stay, marked out of date
  state.compare_methods();
  EXPECT_EQ(counts->back(), 4);
  EXPECT_TRUE(state.comparison_current());
  ASSERT_TRUE(state.open("b.bvh"));
  EXPECT_TRUE(state.comparison().empty()) << "another clip's comparison was kept";
}

TEST(ViewerState, APresetIsPassedToTheExtractorByName) {
  RecordingExtractor recorder;
  kv::ViewerState state(fake_load, recorder.make());
  ASSERT_TRUE(state.open("a.bvh"));
  EXPECT_EQ(recorder.calls->back().weight_preset, kv::WeightPreset::Hierarchy);
  state.apply_weight_preset(kv::WeightPreset::Equal);
  EXPECT_EQ(recorder.calls->back().weight_preset, kv::WeightPreset::Equal);
  state.set_joint_weight(1, 0.25);
  EXPECT_EQ(recorder.calls->back().weight_preset, kv::WeightPreset::Custom);
}
