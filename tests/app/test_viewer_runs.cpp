// The viewer state's runs in the background (RunScheduling) against a test double whose runs
// wait at a gate the test opens: the newest change's result alone is shown, whole; an older run
// is cancelled and its result dropped even when it ends later; a load or the state's end during
// a run; the pictures a run rasterizes with its result. Built and run under ThreadSanitizer too
// (scripts/test.sh).
#include <gtest/gtest.h>
#ifdef __linux__
#include <pthread.h>
#endif

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "viewer/picture_inputs.hpp"
#include "viewer/thread_priority.hpp"
#include "viewer/viewer_state.hpp"

namespace kv = keyscope::viewer;
using keyscope::base::KeySet;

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
  }
  clip->positions = kv::PositionMatrix::Zero(frames, 3 * joints);
  return clip;
}

kv::LoadResult fake_load(const std::string& path) {
  if (path == "a.bvh") return {make_clip(path, 40, 3), ""};
  if (path == "b.bvh") return {make_clip(path, 60, 4), ""};
  return {nullptr, path + ": no such file"};
}

// Keys every `step` frames and the last one, `step` from joint 0's weight (every 10 above one
// half, every 15 at or below).
KeySet keys_every(int frames, int step) {
  KeySet keys;
  for (int f = 0; f < frames; f += step) keys.push_back(f);
  if (keys.back() != frames - 1) keys.push_back(frames - 1);
  return keys;
}

// Runs that start, then wait until the test releases them (in order) or, when they heed it,
// until they are cancelled. Shared by the test and the state's run thread.
// The calling thread's name: Linux's comm, "" where there is none.
std::string this_thread_name() {
#ifdef __linux__
  char name[16] = {};
  if (pthread_getname_np(pthread_self(), name, sizeof name) == 0) return name;
#endif
  return "";
}

struct Gate {
  std::mutex mutex;
  std::condition_variable changed;
  int started = 0;
  int released = 0;  // runs 0 .. released-1 may end
  int ended = 0;
  int cancelled_seen = 0;   // runs that found themselves cancelled
  bool heed_cancel = true;  // false: a slow run that ends anyway, its result late
  std::vector<double> weights;  // joint 0's weight of each run, in start order
  std::vector<int> nices;       // the run thread's nice value in each run, in start order
  std::vector<std::string> thread_names;  // and its name (Linux; empty elsewhere)
  int running = 0;              // runs started and not ended
  int most_running = 0;         // the most at once (one: the runs never overlap)

  void release(int runs) {
    std::lock_guard lock(mutex);
    released += runs;
    changed.notify_all();
  }
  // Waits until `runs` runs have started (or ended); false after 10 s.
  bool wait_started(int runs) {
    std::unique_lock lock(mutex);
    return changed.wait_for(lock, std::chrono::seconds(10), [&] { return started >= runs; });
  }
  bool wait_ended(int runs) {
    std::unique_lock lock(mutex);
    return changed.wait_for(lock, std::chrono::seconds(10), [&] { return ended >= runs; });
  }
};

kv::Extractor gated_extractor(const std::shared_ptr<Gate>& gate) {
  kv::Extractor extractor;
  extractor.methods = {"isodata", "uniform"};
  extractor.run = [](const kv::LoadedClip&, const kv::ExtractionRequest&, const kv::ExtractionView*) {
    ADD_FAILURE() << "the state runs the cancellable form when there is one";
    return kv::ExtractionView{};
  };
  extractor.run_controlled = [gate](const kv::LoadedClip& clip, const kv::ExtractionRequest& request,
                                    const kv::ExtractionView*, kv::RunControl& control) {
    std::unique_lock lock(gate->mutex);
    const int mine = gate->started++;
    gate->weights.push_back(request.joint_weights.at(0));
    gate->nices.push_back(kv::this_thread_nice());
    gate->thread_names.push_back(this_thread_name());
    gate->most_running = std::max(gate->most_running, ++gate->running);
    gate->changed.notify_all();
    // The cancel flag is the state's: look at it every millisecond.
    while (gate->released <= mine && !(gate->heed_cancel && control.cancelled))
      gate->changed.wait_for(lock, std::chrono::milliseconds(1));
    if (control.cancelled) ++gate->cancelled_seen;
    --gate->running;
    ++gate->ended;
    gate->changed.notify_all();
    kv::ExtractionView view;
    view.method = request.method;
    view.keys = keys_every(clip.frame_count(), request.joint_weights.at(0) > 0.5 ? 10 : 15);
    view.time_ms = mine;  // which run this is
    return view;
  };
  extractor.preset_weights = [](const kv::LoadedClip& clip, kv::WeightPreset) {
    return std::vector<double>(clip.motion.joints.size(), 1.0);
  };
  return extractor;
}

// Never waits in the frame of a change, whatever the clip's length.
kv::RunScheduling in_the_background() {
  kv::RunScheduling scheduling;
  scheduling.wait_ms = 0.0;
  scheduling.long_wait_ms = 0.0;
  return scheduling;
}

// in_the_background() with a.bvh (40 frames) a short clip and b.bvh (60) a long one.
kv::RunScheduling short_a_long_b() {
  kv::RunScheduling scheduling = in_the_background();
  scheduling.long_clip_frames = 50;
  return scheduling;
}

// Polls as the window does once a frame until a result is swapped in; false after 10 s.
bool poll_until_shown(kv::ViewerState& state) {
  for (int i = 0; i < 10000; ++i) {
    if (state.poll_runs()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

}  // namespace

TEST(ViewerRuns, AChangeReturnsAtOnceAndItsResultIsShownWholeWhenItsRunEnds) {
  auto gate = std::make_shared<Gate>();
  kv::ViewerState state(fake_load, gated_extractor(gate), in_the_background());
  ASSERT_TRUE(state.open("a.bvh"));
  // The clip plays at once; no result yet.
  EXPECT_EQ(state.playback().frame_count(), 40);
  EXPECT_TRUE(state.run_pending());
  EXPECT_TRUE(state.extraction().keys.empty());
  EXPECT_EQ(state.extraction_count(), 0);
  ASSERT_TRUE(gate->wait_started(1));
  EXPECT_FALSE(state.poll_runs());  // still running: nothing swapped in
  gate->release(1);
  ASSERT_TRUE(poll_until_shown(state));
  EXPECT_FALSE(state.run_pending());
  EXPECT_EQ(state.extraction().keys, keys_every(40, 10));
  EXPECT_EQ(state.extraction_count(), 1);
  EXPECT_TRUE(state.added_keys().empty());  // a new clip's first result marks nothing
  EXPECT_GE(state.last_run_wall_ms(), 0.0);

  state.set_joint_weight(0, 0.2);
  EXPECT_TRUE(state.run_pending());
  EXPECT_EQ(state.extraction().keys, keys_every(40, 10));  // the shown result stays until then
  gate->release(1);
  ASSERT_TRUE(poll_until_shown(state));
  EXPECT_EQ(state.extraction().keys, keys_every(40, 15));
  EXPECT_EQ(state.added_keys(), (KeySet{15}));
  EXPECT_EQ(state.removed_keys(), (KeySet{10, 20}));
  EXPECT_EQ(state.extraction_count(), 2);
}

TEST(ViewerRuns, ASlowOldRunThatEndsAfterANewerChangeIsDropped) {
  auto gate = std::make_shared<Gate>();
  gate->heed_cancel = false;  // the old run goes on to its end
  kv::ViewerState state(fake_load, gated_extractor(gate), in_the_background());
  ASSERT_TRUE(state.open("a.bvh"));
  gate->release(1);
  ASSERT_TRUE(poll_until_shown(state));

  state.set_joint_weight(0, 0.2);  // run 1: slow
  ASSERT_TRUE(gate->wait_started(2));
  state.set_joint_weight(0, 0.9);  // run 2: supersedes it
  gate->release(1);                // run 1 ends now, after the newer change
  ASSERT_TRUE(gate->wait_ended(2));
  for (int frame = 0; frame < 20; ++frame) {
    EXPECT_FALSE(state.poll_runs()) << "run 1's result must never be shown";
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(state.extraction().keys, keys_every(40, 10));
  EXPECT_EQ(state.extraction_count(), 1);
  gate->release(1);
  ASSERT_TRUE(poll_until_shown(state));
  EXPECT_DOUBLE_EQ(state.extraction().time_ms, 2.0);  // run 2's result
  EXPECT_EQ(state.extraction().keys, keys_every(40, 10));
  EXPECT_EQ(state.extraction_count(), 2);
  EXPECT_FALSE(state.run_pending());
  std::lock_guard lock(gate->mutex);
  EXPECT_EQ(gate->weights, (std::vector<double>{1.0, 0.2, 0.9}));
}

TEST(ViewerRuns, ANewerChangeCancelsTheRunGoingAndReplacesOneNotStarted) {
  auto gate = std::make_shared<Gate>();
  gate->heed_cancel = false;  // until both changes are made: run 1 cannot end between them
  kv::ViewerState state(fake_load, gated_extractor(gate), in_the_background());
  ASSERT_TRUE(state.open("a.bvh"));
  gate->release(1);
  ASSERT_TRUE(poll_until_shown(state));

  state.set_joint_weight(0, 0.2);  // run 1 starts and waits
  ASSERT_TRUE(gate->wait_started(2));
  state.set_joint_weight(0, 0.3);  // cancels run 1; waits its turn
  state.set_joint_weight(0, 0.9);  // replaces it before it starts
  {
    std::lock_guard lock(gate->mutex);
    gate->heed_cancel = true;
  }
  ASSERT_TRUE(gate->wait_ended(2));
  {
    std::lock_guard lock(gate->mutex);
    EXPECT_EQ(gate->cancelled_seen, 1);  // run 1 stopped without being released
  }
  ASSERT_TRUE(gate->wait_started(3));
  gate->release(10);
  ASSERT_TRUE(poll_until_shown(state));
  EXPECT_EQ(state.extraction().keys, keys_every(40, 10));
  EXPECT_EQ(state.extraction_count(), 2);
  std::lock_guard lock(gate->mutex);
  EXPECT_EQ(gate->weights, (std::vector<double>{1.0, 0.2, 0.9}));  // 0.3 never ran
}

TEST(ViewerRuns, ALoadDuringARunShowsTheNewClipsResultOnly) {
  auto gate = std::make_shared<Gate>();
  gate->heed_cancel = false;
  kv::ViewerState state(fake_load, gated_extractor(gate), in_the_background());
  ASSERT_TRUE(state.open("a.bvh"));
  gate->release(1);
  ASSERT_TRUE(poll_until_shown(state));
  state.set_joint_weight(0, 0.2);
  ASSERT_TRUE(gate->wait_started(2));

  ASSERT_TRUE(state.open("b.bvh"));  // while a.bvh's run goes on
  EXPECT_EQ(state.clip()->path, "b.bvh");
  EXPECT_TRUE(state.extraction().keys.empty());  // a.bvh's keys are not shown over b.bvh
  gate->release(1);
  ASSERT_TRUE(gate->wait_ended(2));
  EXPECT_FALSE(state.poll_runs());  // a.bvh's late result is dropped
  gate->release(1);
  ASSERT_TRUE(poll_until_shown(state));
  EXPECT_EQ(state.extraction().keys, keys_every(60, 10));
  EXPECT_TRUE(state.added_keys().empty());
  EXPECT_TRUE(state.removed_keys().empty());
}

TEST(ViewerRuns, TheStatesEndDuringARunCancelsItAndWaitsForIt) {
  auto gate = std::make_shared<Gate>();
  {
    kv::ViewerState state(fake_load, gated_extractor(gate), in_the_background());
    ASSERT_TRUE(state.open("a.bvh"));
    ASSERT_TRUE(gate->wait_started(1));
  }  // never released: the end must cancel it, or this hangs
  std::lock_guard lock(gate->mutex);
  EXPECT_EQ(gate->ended, 1);
  EXPECT_EQ(gate->cancelled_seen, 1);
}

TEST(ViewerRuns, AShortClipWaitsInTheFrameOfTheChangeALongOneDoesNot) {
  auto gate = std::make_shared<Gate>();
  gate->release(2);  // a.bvh's two runs end at once, b.bvh's waits
  kv::RunScheduling scheduling;
  scheduling.long_clip_frames = 50;  // a.bvh (40 frames) is short, b.bvh (60) long
  scheduling.wait_ms = 10000.0;      // bounded, yet far longer than these runs
  scheduling.long_wait_ms = 0.0;
  kv::ViewerState state(fake_load, gated_extractor(gate), scheduling);
  ASSERT_TRUE(state.open("a.bvh"));
  EXPECT_FALSE(state.run_pending());
  EXPECT_EQ(state.extraction().keys, keys_every(40, 10));
  state.set_joint_weight(0, 0.2);
  EXPECT_FALSE(state.run_pending());  // in the same frame
  EXPECT_EQ(state.extraction().keys, keys_every(40, 15));

  ASSERT_TRUE(state.open("b.bvh"));
  EXPECT_TRUE(state.run_pending());  // b.bvh's run is not waited for
  EXPECT_TRUE(state.extraction().keys.empty());
  gate->release(1);
  state.finish_runs();
  EXPECT_FALSE(state.run_pending());
  EXPECT_EQ(state.extraction().keys, keys_every(60, 10));
}

// The warm-up (RunScheduling::warm_up): once a short clip's first result is shown, the same
// request runs once more on the run thread; its result is never shown nor counted, a change
// cancels it when it is still going, and a long clip gets none.
// RunScheduling::background_priority: a long clip's runs go at the lowered priority, a short
// clip's (which the frame of a change waits for) at the UI thread's again, on a new run thread,
// since a lowered thread cannot be raised back; the UI thread itself is never lowered.
TEST(ViewerRuns, ALongClipsRunsGoBelowTheUiAndAShortClipsAtItsPriority) {
#ifndef __linux__
  GTEST_SKIP() << "per-thread priorities are Linux's";
#endif
  const int ui = kv::this_thread_nice();
  const int lowered = std::min(19, ui + kv::kBackgroundNiceIncrement);
  auto gate = std::make_shared<Gate>();
  gate->release(100);  // every run ends at once
  kv::RunScheduling scheduling = short_a_long_b();
  scheduling.background_priority = true;
  kv::ViewerState state(fake_load, gated_extractor(gate), scheduling);
  ASSERT_TRUE(state.open("b.bvh"));
  state.finish_runs();
  state.set_joint_weight(0, 0.2);
  state.finish_runs();
  ASSERT_TRUE(state.open("a.bvh"));
  state.finish_runs();
  state.set_joint_weight(0, 0.3);
  state.finish_runs();
  ASSERT_TRUE(state.open("b.bvh"));
  state.finish_runs();
  EXPECT_EQ(state.extraction().keys, keys_every(60, 10));
  {
    std::lock_guard lock(gate->mutex);
    EXPECT_EQ(gate->nices, (std::vector<int>{lowered, lowered, ui, ui, lowered}));
    // Lowered or not, the runs' threads say what they are (top -H, perf, gdb).
    EXPECT_EQ(gate->thread_names, std::vector<std::string>(5, "keyscope-run"));
  }
  EXPECT_EQ(kv::this_thread_nice(), ui) << "the UI thread was lowered";
  // A short clip's run, on its new thread, starts only once the lowered thread's run (cancelled)
  // has ended: one run at a time, as the clip's worker pool needs.
  {
    std::lock_guard lock(gate->mutex);
    gate->released = gate->started;  // the next run waits at the gate, cancelled or not
    gate->heed_cancel = false;
    gate->most_running = 0;
  }
  state.set_joint_weight(0, 0.4);  // b.bvh: a background run, held at the gate
  ASSERT_TRUE(gate->wait_started(6));
  ASSERT_TRUE(state.open("a.bvh"));  // cancels it; a's run goes on a new thread
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // time for a's run to start too early
  gate->release(100);
  state.finish_runs();
  {
    std::lock_guard lock(gate->mutex);
    EXPECT_EQ(gate->most_running, 1) << "a retired thread's run and the new thread's overlapped";
    EXPECT_EQ(gate->nices.back(), ui);
  }
  EXPECT_EQ(state.extraction().keys, keys_every(40, 10));
  // Off (the default): every run at the UI's priority.
  auto plain_gate = std::make_shared<Gate>();
  plain_gate->release(100);
  kv::ViewerState plain_state(fake_load, gated_extractor(plain_gate), short_a_long_b());
  ASSERT_TRUE(plain_state.open("b.bvh"));
  plain_state.finish_runs();
  std::lock_guard lock(plain_gate->mutex);
  EXPECT_EQ(plain_gate->nices, (std::vector<int>{ui}));
}

TEST(ViewerRuns, TheWarmUpRunIsNeverShownAndTheFirstChangeSupersedesIt) {
  auto gate = std::make_shared<Gate>();
  gate->release(1);  // the load's run ends, the warm-up waits at the gate
  kv::RunScheduling scheduling = short_a_long_b();
  scheduling.warm_up = true;
  kv::ViewerState state(fake_load, gated_extractor(gate), scheduling);
  ASSERT_TRUE(state.open("a.bvh"));
  state.finish_runs();
  EXPECT_EQ(state.extraction().keys, keys_every(40, 10));
  EXPECT_EQ(state.extraction_count(), 1);
  ASSERT_TRUE(gate->wait_started(2));  // the warm-up: the same request again
  EXPECT_FALSE(state.run_pending());
  EXPECT_FALSE(state.poll_runs());
  // The first change cancels it (the gated run heeds the flag) and its own run is shown.
  state.set_joint_weight(0, 0.2);
  ASSERT_TRUE(gate->wait_ended(2));
  gate->release(2);  // the change's run (start 2) may end
  state.finish_runs();
  EXPECT_EQ(gate->cancelled_seen, 1);
  EXPECT_EQ(state.extraction().keys, keys_every(40, 15));
  EXPECT_EQ(state.extraction_count(), 2);
  {
    std::lock_guard lock(gate->mutex);
    EXPECT_EQ(gate->weights, (std::vector<double>{1.0, 1.0, 0.2}));
  }
  // A warm-up that ends is dropped as well: the shown result and the count stay.
  gate->release(10);
  ASSERT_TRUE(state.open("a.bvh"));
  state.finish_runs();
  ASSERT_TRUE(gate->wait_ended(5));  // the load's run and its warm-up
  EXPECT_FALSE(state.poll_runs());
  EXPECT_EQ(state.extraction().keys, keys_every(40, 10));
  EXPECT_EQ(state.extraction_count(), 3);
  // A long clip: no warm-up after its first result.
  ASSERT_TRUE(state.open("b.bvh"));
  state.finish_runs();
  EXPECT_EQ(state.extraction().keys, keys_every(60, 10));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::lock_guard lock(gate->mutex);
  EXPECT_EQ(gate->started, 6);
}

TEST(ViewerRuns, TheComparisonWaitsForTheNewestChangesRun) {
  auto gate = std::make_shared<Gate>();
  kv::Extractor extractor = gated_extractor(gate);
  auto compared_at = std::make_shared<int>(-1);
  extractor.compare = [compared_at](const kv::LoadedClip&, const kv::ExtractionRequest&, int count) {
    *compared_at = count;
    kv::MethodComparison row;
    row.method = "isodata";
    row.keys = count;
    return std::vector<kv::MethodComparison>{row};
  };
  kv::ViewerState state(fake_load, extractor, in_the_background());
  ASSERT_TRUE(state.open("a.bvh"));
  gate->release(1);
  ASSERT_TRUE(poll_until_shown(state));
  state.set_joint_weight(0, 0.2);
  std::thread opener([&] {
    gate->wait_started(2);
    gate->release(1);
  });
  state.compare_methods();
  opener.join();
  EXPECT_EQ(*compared_at, static_cast<int>(keys_every(40, 15).size()));
  EXPECT_TRUE(state.comparison_current());
}

// A long clip's result holds hundreds of megabytes; the one a newer result replaces is freed on
// the run thread, not in the frame that swaps the newer one in.
TEST(ViewerRuns, AReplacedResultIsFreedOffTheFramesThread) {
  struct Freed {
    std::mutex mutex;
    std::condition_variable changed;
    std::vector<std::thread::id> threads;  // where each result's run was freed
  };
  auto gate = std::make_shared<Gate>();
  auto freed = std::make_shared<Freed>();
  kv::Extractor extractor = gated_extractor(gate);
  extractor.run_controlled = [inner = extractor.run_controlled, freed](
                                 const kv::LoadedClip& clip, const kv::ExtractionRequest& request,
                                 const kv::ExtractionView* previous, kv::RunControl& control) {
    kv::ExtractionView view = inner(clip, request, previous, control);
    view.run = std::shared_ptr<const keyscope::analysis::Run>(new keyscope::analysis::Run,
                                                               [freed](const keyscope::analysis::Run* run) {
                                                                 delete run;
                                                                 std::lock_guard lock(freed->mutex);
                                                                 freed->threads.push_back(std::this_thread::get_id());
                                                                 freed->changed.notify_all();
                                                               });
    return view;
  };
  kv::ViewerState state(fake_load, std::move(extractor), in_the_background());
  ASSERT_TRUE(state.open("a.bvh"));
  gate->release(1);
  ASSERT_TRUE(poll_until_shown(state));
  state.set_joint_weight(0, 0.2);
  gate->release(1);
  ASSERT_TRUE(poll_until_shown(state));
  EXPECT_EQ(state.extraction().keys, keys_every(40, 15));
  ASSERT_NE(state.extraction().run, nullptr) << "the shown result keeps its run";
  std::unique_lock lock(freed->mutex);
  ASSERT_TRUE(freed->changed.wait_for(lock, std::chrono::seconds(10), [&] { return !freed->threads.empty(); }))
      << "the replaced result was never freed";
  EXPECT_EQ(freed->threads.size(), 1u);
  EXPECT_NE(freed->threads.front(), std::this_thread::get_id());
}

namespace {

// The gated runs with what the panels' pictures show: an error per frame, clusters of ten
// frames, a dispersion curve with its minimum.
kv::Extractor gated_extractor_with_curves(const std::shared_ptr<Gate>& gate) {
  kv::Extractor extractor = gated_extractor(gate);
  extractor.run_controlled = [inner = extractor.run_controlled](const kv::LoadedClip& clip,
                                                                const kv::ExtractionRequest& request,
                                                                const kv::ExtractionView* previous,
                                                                kv::RunControl& control) {
    kv::ExtractionView view = inner(clip, request, previous, control);
    for (int f = 0; f < clip.frame_count(); ++f) {
      view.frame_error_cm.push_back(0.1 * (f % 7) * request.joint_weights.at(0));
      view.cluster_of_frame.push_back(f / 10);
    }
    for (int c = 0; c * 10 < clip.frame_count(); ++c) view.clusters.push_back({c * 10, c * 10 + 9, 10, c * 10, 0.0});
    for (int t = 1; t <= 30; ++t) view.dispersion_curve.push_back(1.0 + (t - 12) * (t - 12));
    view.threshold_T = 12;
    return view;
  };
  return extractor;
}

kv::PictureLayouts some_layouts() {
  kv::PictureLayouts layouts;
  kv::TimelineLayout timeline;
  timeline.origin_x = 8;
  timeline.origin_y = 500;
  timeline.avail_x = 664;
  timeline.avail_y = 130;
  timeline.track = {30, 32, 36, 255};
  timeline.grid = {50, 53, 60, 255};
  timeline.curve = {250, 170, 60, 255};
  timeline.removed = {240, 80, 80, 255};
  timeline.added = {90, 220, 120, 255};
  timeline.glitch = {255, 150, 40, 255};
  timeline.pinned_key = {255, 215, 64, 255};
  timeline.hand_added_key = {80, 200, 255, 255};
  layouts.timeline = timeline;
  kv::ThresholdLayout threshold;
  threshold.x = 700;
  threshold.y = 60;
  threshold.width = 300;
  threshold.height = 140;
  threshold.panel_background = {27, 28, 32, 255};
  threshold.track = {30, 32, 36, 255};
  threshold.curve = {66, 150, 250, 255};
  threshold.minimum = {250, 170, 60, 255};
  layouts.threshold = threshold;
  return layouts;
}

// The timeline's input as a panel builds it from the state for `layouts` in the frame after the
// swap.
kv::TimelinePictureInput timeline_input_of(const kv::ViewerState& state, const kv::PictureLayouts& layouts) {
  const int frames = state.clip()->frame_count();
  const kv::TimelineGeometry tl = kv::timeline_geometry(*layouts.timeline, frames);
  return kv::timeline_picture_input(*layouts.timeline, frames, kv::timeline_columns(state.extraction(), frames, tl.width),
                                    state.extraction(),
                                    {state.edits(), state.added_keys(), state.removed_keys(), state.selected_cluster(),
                                     state.clip()->glitches});
}

kv::ThresholdPictureInput threshold_input_of(const kv::ViewerState& state, const kv::PictureLayouts& layouts) {
  return kv::threshold_picture_input(
      *layouts.threshold, kv::threshold_columns(state.extraction().dispersion_curve, layouts.threshold->width),
      state.extraction());
}

}  // namespace

// A long clip's pictures take longer to rasterize than a frame has; a run in the background
// rasterizes its result's for the layouts the panels last drew, and hands them over with it: the
// very input the panels build from the state once it is shown, and the pixels a rasterize of
// that input gives.
TEST(ViewerRuns, ARunInTheBackgroundHandsOverItsResultsPicturesForTheLatestLayouts) {
  auto gate = std::make_shared<Gate>();
  kv::ViewerState state(fake_load, gated_extractor_with_curves(gate), in_the_background());
  ASSERT_TRUE(state.open("a.bvh"));
  ASSERT_TRUE(gate->wait_started(1));
  // Handed over while the run goes (the run reads them when it ends).
  const kv::PictureLayouts layouts = some_layouts();
  state.set_picture_layouts(layouts);
  gate->release(1);
  ASSERT_TRUE(poll_until_shown(state));
  const auto check = [&](const char* which) {
    const kv::PreparedPictures* prepared = state.prepared_pictures();
    ASSERT_NE(prepared, nullptr) << which;
    ASSERT_TRUE(prepared->timeline.has_value()) << which;
    ASSERT_TRUE(prepared->threshold.has_value()) << which;
    EXPECT_EQ(prepared->timeline->input, timeline_input_of(state, layouts)) << which;
    EXPECT_EQ(prepared->timeline->picture, kv::rasterize_timeline(prepared->timeline->input)) << which;
    EXPECT_EQ(prepared->threshold->input, threshold_input_of(state, layouts)) << which;
    EXPECT_EQ(prepared->threshold->picture, kv::rasterize_threshold(prepared->threshold->input)) << which;
  };
  check("the first result");
  // A change marks the keys it adds and removes, and the selected cluster dims the others: the
  // prepared picture shows both.
  state.select_cluster(2);
  kv::PictureLayouts selected = layouts;
  selected.selected_cluster = 2;
  state.set_picture_layouts(selected);
  state.set_joint_weight(0, 0.2);
  gate->release(1);
  ASSERT_TRUE(poll_until_shown(state));
  ASSERT_FALSE(state.added_keys().empty());
  ASSERT_FALSE(state.removed_keys().empty());
  EXPECT_EQ(state.selected_cluster(), 2);
  check("a weight change's result");
  EXPECT_FALSE(state.prepared_pictures()->timeline->input.added_left.empty());
  EXPECT_FALSE(state.prepared_pictures()->timeline->input.removed_x.empty());
}

// A result run on the calling thread (no background, `keyscope render`) comes without pictures:
// the panels rasterize them in that frame as before.
TEST(ViewerRuns, AResultRunInPlaceComesWithoutPictures) {
  auto gate = std::make_shared<Gate>();
  gate->release(10);
  kv::ViewerState in_place(fake_load, gated_extractor_with_curves(gate));
  in_place.set_picture_layouts(some_layouts());
  ASSERT_TRUE(in_place.open("a.bvh"));
  EXPECT_FALSE(in_place.run_pending());
  EXPECT_EQ(in_place.prepared_pictures(), nullptr);
}
