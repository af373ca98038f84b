// Extraction benchmarks: the paper's pipeline on CMU 01_01 (2752 frames; target
// <= 5 ms) and on synthetic 31-joint clips of 10k, 100k and 432k frames (an hour at 120 Hz;
// target: time per frame within 1.5x from 10k to 432k). The "ns_per_frame" counter is what to
// compare across sizes; the baselines run beside them at ISODATA's count. IsodataPose: the same
// in pose space (--clusters pose, default window), on 01_03 and the synthetic sizes.
//
// Every size is measured with warm pages (see keep_freed_memory): glibc recycles freed blocks
// below its dynamic mmap threshold (at most 32 MiB) but maps larger ones afresh and faults them
// in again on every iteration, so the 10k clip (about 20 MB) used to be measured warm and the
// 100k and 432k clips with a first-touch page fault per 4 KiB (about 12 us each in the CI VM):
// a property of the allocator, not of the extraction. One untimed extraction warms each case.
#include <benchmark/benchmark.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <limits>
#include <map>
#include <memory>
#include <string>

#include "../extract/synthetic.hpp"
#include "keyscope/base/parallel.hpp"
#include "keyscope/extract/baselines.hpp"
#include "keyscope/extract/isodata.hpp"
#include "keyscope/motion/bvh_reader.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

// Before any benchmark: serve every allocation from the heap and never give freed memory back.
[[maybe_unused]] const bool keep_freed_memory = [] {
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
#endif
  return true;
}();

// A CMU clip of Debian's assimp-testmodels as the extraction sees it (read once).
const kb::MotionData& cmu_clip(const std::string& name) {
  static std::map<std::string, std::unique_ptr<kb::MotionData>> cache;
  auto& slot = cache[name];
  if (!slot) {
    const auto result = keyscope::motion::read_bvh_file(std::string(KEYSCOPE_CMU_DIR) + "/" + name);
    if (!result.ok()) throw std::runtime_error("cannot read " + name + ": " + result.error->to_string());
    slot = std::make_unique<kb::MotionData>(keyscope::motion::to_motion_data(*result.clip));
  }
  return *slot;
}

const kb::MotionData& cmu_01_01() { return cmu_clip("01_01.bvh"); }

const kb::MotionData& synthetic(int frames) {
  static std::map<int, std::unique_ptr<kb::MotionData>> cache;
  auto& slot = cache[frames];
  if (!slot) slot = std::make_unique<kb::MotionData>(ke::synthetic::wavy_clip(frames, 31));
  return *slot;
}

ke::Settings pose_space(double window_seconds = ke::Settings{}.pose_window_seconds) {
  ke::Settings settings;
  settings.cluster_space = ke::ClusterSpace::Pose;
  settings.pose_window_seconds = window_seconds;
  return settings;
}

void run_isodata(benchmark::State& state, const kb::MotionData& motion, ke::Settings settings = {}) {
  settings.skip_leading_frames = ke::leading_tpose_frames(motion);
  benchmark::DoNotOptimize(ke::extract_isodata(motion, settings).keys.size());  // warm-up
  std::size_t keys = 0;
  for (auto _ : state) {
    const ke::ExtractionResult result = ke::extract_isodata(motion, settings);
    keys = result.keys.size();
    benchmark::DoNotOptimize(keys);
  }
  state.counters["frames"] = motion.frame_count();
  state.counters["keys"] = static_cast<double>(keys);
  state.counters["ns_per_frame"] = benchmark::Counter(
      static_cast<double>(motion.frame_count()) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Isodata_01_01(benchmark::State& state) { run_isodata(state, cmu_01_01()); }
BENCHMARK(BM_Isodata_01_01)->Unit(benchmark::kMillisecond);

// Eq. 1's rotation reading (--distance rotation) on the same clip: its ratio to BM_Isodata_01_01
// in the same run is the cost of the quaternion features and the per-joint angle.
void BM_IsodataRotation_01_01(benchmark::State& state) {
  ke::Settings settings;
  settings.distance = ke::FrameMetric::Rotation;
  run_isodata(state, cmu_01_01(), settings);
}
BENCHMARK(BM_IsodataRotation_01_01)->Unit(benchmark::kMillisecond);

// The same two readings with the features kept (the viewer's weight change, one thread): the
// clustering alone, Arg 0 Euler, Arg 1 rotation.
void BM_IsodataKeptFeatures_01_01(benchmark::State& state) {
  const kb::MotionData& motion = cmu_01_01();
  ke::Settings settings;
  settings.distance = state.range(0) == 0 ? ke::FrameMetric::Euler : ke::FrameMetric::Rotation;
  settings.skip_leading_frames = ke::leading_tpose_frames(motion);
  const auto features = ke::isodata_features(motion, settings);
  benchmark::DoNotOptimize(ke::extract_isodata(motion, settings, features).keys.size());
  for (auto _ : state) {
    const ke::ExtractionResult result = ke::extract_isodata(motion, settings, features);
    benchmark::DoNotOptimize(result.keys.data());
  }
}
BENCHMARK(BM_IsodataKeptFeatures_01_01)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// 01_03 (4511 frames) is the clip the viewer's frame budget is measured on.
void BM_Isodata_01_03(benchmark::State& state) { run_isodata(state, cmu_clip("01_03.bvh")); }
BENCHMARK(BM_Isodata_01_03)->Unit(benchmark::kMillisecond);

// The viewer's weight change on 01_03 (features kept, extract_isodata with a WorkerPool of
// Arg threads): Arg 1 is the one-thread baseline of the same run, the ratio what the pool buys.
// Wall time (UseRealTime): the other threads' work is not in the caller's CPU time.
void BM_IsodataWeightChange_01_03(benchmark::State& state) {
  const kb::MotionData& motion = cmu_clip("01_03.bvh");
  ke::Settings settings;
  settings.skip_leading_frames = ke::leading_tpose_frames(motion);
  const auto features = ke::isodata_features(motion, settings);
  kb::WorkerPool workers(static_cast<int>(state.range(0)));
  benchmark::DoNotOptimize(ke::extract_isodata(motion, settings, features, &workers).keys.size());
  for (auto _ : state) {
    const ke::ExtractionResult result = ke::extract_isodata(motion, settings, features, &workers);
    benchmark::DoNotOptimize(result.keys.data());
  }
}
BENCHMARK(BM_IsodataWeightChange_01_03)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_Isodata_Synthetic(benchmark::State& state) {
  run_isodata(state, synthetic(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_Isodata_Synthetic)->Arg(10000)->Arg(100000)->Arg(432000)->Unit(benchmark::kMillisecond);

// Pose space (--clusters pose) with the default temporal candidate window (0.5 s): the same
// sizes, so its ns_per_frame from 10k to 432k shows the work per iteration is linear in N.
void BM_IsodataPose_01_03(benchmark::State& state) {
  run_isodata(state, cmu_clip("01_03.bvh"), pose_space());
}
BENCHMARK(BM_IsodataPose_01_03)->Unit(benchmark::kMillisecond);

void BM_IsodataPose_Synthetic(benchmark::State& state) {
  run_isodata(state, synthetic(static_cast<int>(state.range(0))), pose_space());
}
BENCHMARK(BM_IsodataPose_Synthetic)->Arg(10000)->Arg(100000)->Arg(432000)->Unit(benchmark::kMillisecond);

// The baseline: every cluster a candidate (--pose-window inf, classic ISODATA, N x clusters
// distances per iteration), only at 10k frames (it grows with N^2).
void BM_IsodataPoseExhaustive_Synthetic(benchmark::State& state) {
  run_isodata(state, synthetic(static_cast<int>(state.range(0))),
              pose_space(std::numeric_limits<double>::infinity()));
}
BENCHMARK(BM_IsodataPoseExhaustive_Synthetic)->Arg(10000)->Unit(benchmark::kMillisecond);

// The window's cost on the three CMU clips, the time column of docs/paper-readings.md §6: the
// argument is W in milliseconds, 0 for inf (every cluster a candidate), -1 for runs of frames
// (the default cluster space, the baseline in the same run).
void BM_IsodataPoseWindow(benchmark::State& state, const char* clip) {
  if (state.range(0) < 0) return run_isodata(state, cmu_clip(clip));
  const double window = state.range(0) > 0 ? static_cast<double>(state.range(0)) / 1000.0
                                           : std::numeric_limits<double>::infinity();
  run_isodata(state, cmu_clip(clip), pose_space(window));
}
BENCHMARK_CAPTURE(BM_IsodataPoseWindow, 01_01, "01_01.bvh")
    ->Arg(-1)->Arg(50)->Arg(100)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000)->Arg(5000)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_IsodataPoseWindow, 01_03, "01_03.bvh")
    ->Arg(-1)->Arg(50)->Arg(100)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000)->Arg(5000)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_IsodataPoseWindow, Boxing_Toes, "Boxing_Toes.bvh")
    ->Arg(-1)->Arg(50)->Arg(100)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000)->Arg(5000)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_Saliency_01_01(benchmark::State& state) {
  const kb::MotionData& motion = cmu_01_01();
  for (auto _ : state) benchmark::DoNotOptimize(ke::saliency_keys(motion, {}, 113));
}
BENCHMARK(BM_Saliency_01_01)->Unit(benchmark::kMillisecond);

}  // namespace
