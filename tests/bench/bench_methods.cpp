// The methods beyond the paper on CMU 01_03.bvh (4511 frames, 120 Hz), at the paper's count
// floor(N/25) + 2 = 182 unless an argument says otherwise. Targets: the exact optimum
// <= 200 ms on the full clip, the greedy methods (uniform, saliency, simplify) <= 10 ms.
//
// Baseline for the optimum, measured in the same run: the plain O(K N^2 D) programme
// (optimal_keys_plain), once on the full clip (several seconds: one iteration) and on the first
// 1500 frames (62 keys) beside the fast solver on the same slice. Compare
// BM_OptimalPlain_01_03 with BM_OptimalFast_01_03/0, and the two Prefix1500 lines.
//
// BM_Method/<name>: the registry entry as the CLI runs it (ChordCost built inside); the other
// families time the solver alone on a prepared ChordCost / error measure.
// Run: build/tests/bench/keyscope_bench --benchmark_filter='Method|Optimal|Budget|Minimax'
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "keyscope/base/parallel.hpp"
#include "keyscope/extract/baselines.hpp"
#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/cubic_cost.hpp"
#include "keyscope/extract/kmeans.hpp"
#include "keyscope/extract/max_error.hpp"
#include "keyscope/extract/methods.hpp"
#include "keyscope/extract/optimal.hpp"
#include "keyscope/extract/simplify.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/clip_analysis.hpp"
#include "keyscope/motion/forward_kinematics.hpp"

namespace {

namespace kb = keyscope::base;
namespace ke = keyscope::extract;
namespace km = keyscope::motion;

const km::Clip& clip_01_03() {
  static const km::Clip clip = [] {
    km::BvhReadResult read = km::read_bvh_file(std::string(KEYSCOPE_CMU_DIR) + "/01_03.bvh");
    if (!read.ok()) throw std::runtime_error(read.error->to_string());
    return std::move(*read.clip);
  }();
  return clip;
}

const kb::MotionData& motion_01_03() {
  static const kb::MotionData motion = km::to_motion_data(clip_01_03());
  return motion;
}

// Eq. 7's columns: the rotation channels.
const ke::ChordCost& cost_01_03() {
  static const ke::ChordCost cost(motion_01_03().channels, motion_01_03().rotation_columns());
  return cost;
}

const ke::ChordCost& cost_prefix() {
  static const kb::ChannelMatrix prefix = motion_01_03().channels.topRows(1500);
  static const ke::ChordCost cost(prefix, motion_01_03().rotation_columns());
  return cost;
}

// World positions of every joint and end site (the "--max-error 1cm" measure), and 1 cm in the
// clip's units.
const km::PositionMatrix& positions_01_03() {
  static const km::PositionMatrix positions = km::world_positions_all_frames(clip_01_03());
  return positions;
}
double one_cm_in_units() {
  return 0.01 / km::meters_per_unit(km::guess_units(clip_01_03()).unit);
}

int paper_count(int frames) { return frames / 25 + 2; }

// --- the optimum ---------------------------------------------------------------------------

void BM_OptimalFast_01_03(benchmark::State& state) {
  const ke::ChordCost& cost = cost_01_03();
  const int keys = state.range(0) > 0 ? static_cast<int>(state.range(0)) : paper_count(cost.frame_count());
  for (auto _ : state) benchmark::DoNotOptimize(ke::optimal_keys(cost, keys));
  state.counters["keys"] = keys;
}
// 0: the paper's count (182); 92 and 362 are 2% and 8% of the frames; 200 is a count no price
// gives (a duality gap: the slower layered path of optimal.hpp's fact 3).
BENCHMARK(BM_OptimalFast_01_03)->Arg(0)->Arg(92)->Arg(200)->Arg(362)->Unit(benchmark::kMillisecond);

// The optimum under the cubic reconstruction (`--method optimal --interp cubic`): the fitted
// Hermite's cost on the quaternion components and the root position, weighted by the extent of
// the points each joint moves (cubic_cost.hpp). Target: within 3x of BM_OptimalFast_01_03.
const ke::CubicCost& cubic_cost_01_03() {
  static const ke::CubicCost cost = [] {
    const km::Clip& clip = clip_01_03();
    std::vector<int> parents, joints;
    int motion_joint = 0;
    for (const km::Joint& joint : clip.joints) {
      parents.push_back(joint.parent);
      joints.push_back(joint.is_end_site ? -1 : motion_joint++);
    }
    const ke::CubicWeights weights = ke::subtree_weights(motion_01_03(), positions_01_03(), parents, joints);
    return ke::CubicCost(ke::cubic_cost_values(motion_01_03(), weights));
  }();
  return cost;
}

void BM_OptimalCubic_01_03(benchmark::State& state) {
  const ke::CubicCost& cost = cubic_cost_01_03();
  const int keys = state.range(0) > 0 ? static_cast<int>(state.range(0)) : paper_count(cost.frame_count());
  for (auto _ : state) benchmark::DoNotOptimize(ke::optimal_keys(cost, keys));
  state.counters["keys"] = keys;
}
BENCHMARK(BM_OptimalCubic_01_03)->Arg(0)->Arg(92)->Arg(200)->Arg(362)->Unit(benchmark::kMillisecond);

// The same two optima on a worker pool of two threads (the CLI's and the viewer's: the clip's
// pool), in real time: the segment costs and the check of long segments run on both threads.
void optimal_on_two_threads(benchmark::State& state, const ke::SegmentCost& cost) {
  kb::WorkerPool workers(2);
  ke::OptimalOptions options;
  options.workers = &workers;
  const int keys = paper_count(cost.frame_count());
  for (auto _ : state) benchmark::DoNotOptimize(ke::optimal_keys(cost, keys, options));
  state.counters["keys"] = keys;
}
void BM_OptimalFastTwoThreads_01_03(benchmark::State& state) { optimal_on_two_threads(state, cost_01_03()); }
BENCHMARK(BM_OptimalFastTwoThreads_01_03)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_OptimalCubicTwoThreads_01_03(benchmark::State& state) { optimal_on_two_threads(state, cubic_cost_01_03()); }
BENCHMARK(BM_OptimalCubicTwoThreads_01_03)->Unit(benchmark::kMillisecond)->UseRealTime();

// The cost's own set-up (quaternions, weights' blocks), which the CLI pays once per run.
void BM_CubicCostSetup_01_03(benchmark::State& state) {
  const ke::CubicWeights weights;
  for (auto _ : state) benchmark::DoNotOptimize(ke::CubicCost(ke::cubic_cost_values(motion_01_03(), weights)));
}
BENCHMARK(BM_CubicCostSetup_01_03)->Unit(benchmark::kMillisecond);

void BM_OptimalFast_Prefix1500(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(ke::optimal_keys(cost_prefix(), paper_count(1500)));
}
BENCHMARK(BM_OptimalFast_Prefix1500)->Unit(benchmark::kMillisecond);

void BM_OptimalPlain_01_03(benchmark::State& state) {
  const ke::ChordCost& cost = cost_01_03();
  for (auto _ : state) benchmark::DoNotOptimize(ke::optimal_keys_plain(cost, paper_count(cost.frame_count())));
}
BENCHMARK(BM_OptimalPlain_01_03)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_OptimalPlain_Prefix1500(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(ke::optimal_keys_plain(cost_prefix(), paper_count(1500)));
}
BENCHMARK(BM_OptimalPlain_Prefix1500)->Unit(benchmark::kMillisecond)->Iterations(2);

// --- solvers alone on a prepared cost ------------------------------------------------------

void BM_Uniform_01_03(benchmark::State& state) {
  const int frames = motion_01_03().frame_count();
  for (auto _ : state) benchmark::DoNotOptimize(ke::uniform_keys(frames, paper_count(frames)));
}
BENCHMARK(BM_Uniform_01_03)->Unit(benchmark::kMillisecond);

void BM_Saliency_01_03(benchmark::State& state) {
  const kb::MotionData& motion = motion_01_03();
  const ke::Settings settings;
  for (auto _ : state) benchmark::DoNotOptimize(ke::saliency_keys(motion, settings, paper_count(motion.frame_count())));
}
BENCHMARK(BM_Saliency_01_03)->Unit(benchmark::kMillisecond);

void BM_Simplify_01_03(benchmark::State& state) {
  const ke::ChordCost& cost = cost_01_03();
  for (auto _ : state) benchmark::DoNotOptimize(ke::simplify_keys(cost, {paper_count(cost.frame_count()), 0.0}));
}
BENCHMARK(BM_Simplify_01_03)->Unit(benchmark::kMillisecond);

void BM_Minimax_01_03(benchmark::State& state) {
  const ke::ChordCost& cost = cost_01_03();
  const ke::SegmentMaxError error = ke::channel_max_error(cost);
  for (auto _ : state)
    benchmark::DoNotOptimize(ke::minimax_keys(error, cost.frame_count(), paper_count(cost.frame_count())));
}
BENCHMARK(BM_Minimax_01_03)->Unit(benchmark::kMillisecond);

void BM_KMeans_01_03(benchmark::State& state) {
  const ke::ChordCost& cost = cost_01_03();
  for (auto _ : state) benchmark::DoNotOptimize(ke::kmeans_keys(cost, {paper_count(cost.frame_count()), 50}));
}
BENCHMARK(BM_KMeans_01_03)->Unit(benchmark::kMillisecond);

// --- the error budget: exact (fewest keys) and the greedy beside it ------------------------

// The argument: the tolerance in degrees (--max-error 2deg, 5deg, 10deg).
void BM_BudgetExactDeg_01_03(benchmark::State& state) {
  const ke::ChordCost& cost = cost_01_03();
  const ke::SegmentMaxError error = ke::channel_max_error(cost);
  const double degrees = static_cast<double>(state.range(0));
  kb::KeySet keys;
  for (auto _ : state) benchmark::DoNotOptimize(keys = ke::budget_keys(error, cost, degrees));
  state.counters["keys"] = static_cast<double>(keys.size());
}
BENCHMARK(BM_BudgetExactDeg_01_03)->Arg(2)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond);

void BM_BudgetGreedyDeg_01_03(benchmark::State& state) {
  const ke::ChordCost& cost = cost_01_03();
  const ke::SegmentMaxError error = ke::channel_max_error(cost);
  const double degrees = static_cast<double>(state.range(0));
  kb::KeySet keys;
  for (auto _ : state) benchmark::DoNotOptimize(keys = ke::budget_keys_greedy(error, cost.frame_count(), degrees));
  state.counters["keys"] = static_cast<double>(keys.size());
}
BENCHMARK(BM_BudgetGreedyDeg_01_03)->Arg(2)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond);

// The position budget on the chord of world positions (before the CLI's forward-kinematics
// repair pass, which lives in app/).
void BM_BudgetExact1cm_01_03(benchmark::State& state) {
  const km::PositionMatrix& positions = positions_01_03();
  const ke::ChordCost bounds(positions);
  const ke::SegmentMaxError error = ke::point_max_error(positions);
  const double limit = one_cm_in_units();
  kb::KeySet keys;
  for (auto _ : state) benchmark::DoNotOptimize(keys = ke::budget_keys(error, bounds, limit));
  state.counters["keys"] = static_cast<double>(keys.size());
}
BENCHMARK(BM_BudgetExact1cm_01_03)->Unit(benchmark::kMillisecond);

// The same two budgets under the cubic reconstruction (`--max-error 1cm --interp cubic`, `2deg`):
// the fitted Hermite of the world positions and of the rotation channels, the cost built as the
// CLI builds it. Target: within 3x of BM_BudgetExact1cm_01_03 and BM_BudgetExactDeg_01_03/2.
void BM_BudgetCubic1cm_01_03(benchmark::State& state) {
  const km::PositionMatrix& positions = positions_01_03();
  const ke::CubicCost bounds(positions);
  const ke::SegmentMaxError error = ke::cubic_point_max_error(positions);
  const double limit = one_cm_in_units();
  kb::KeySet keys;
  for (auto _ : state) benchmark::DoNotOptimize(keys = ke::budget_keys(error, bounds, limit));
  state.counters["keys"] = static_cast<double>(keys.size());
}
BENCHMARK(BM_BudgetCubic1cm_01_03)->Unit(benchmark::kMillisecond);

void BM_BudgetCubicDeg_01_03(benchmark::State& state) {
  const kb::MotionData& motion = motion_01_03();
  const std::vector<int> columns = motion.rotation_columns();
  kb::ChannelMatrix rotations(motion.frame_count(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t c = 0; c < columns.size(); ++c)
    rotations.col(static_cast<Eigen::Index>(c)) = motion.channels.col(columns[c]);
  const ke::CubicCost cost(rotations);
  const ke::SegmentMaxError error = ke::cubic_channel_max_error(cost);
  const double degrees = static_cast<double>(state.range(0));
  kb::KeySet keys;
  for (auto _ : state) benchmark::DoNotOptimize(keys = ke::budget_keys(error, cost, degrees));
  state.counters["keys"] = static_cast<double>(keys.size());
}
BENCHMARK(BM_BudgetCubicDeg_01_03)->Arg(2)->Unit(benchmark::kMillisecond);

// --- every registry method as the CLI runs it ----------------------------------------------

void BM_Method(benchmark::State& state, const char* name) {
  const kb::MotionData& motion = motion_01_03();
  const ke::Settings settings;
  const int keys = paper_count(motion.frame_count());
  for (auto _ : state) benchmark::DoNotOptimize(ke::select_keys(name, motion, settings, keys));
}
BENCHMARK_CAPTURE(BM_Method, uniform, "uniform")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Method, saliency, "saliency")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Method, simplify, "simplify")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Method, kmeans, "kmeans")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Method, minimax, "minimax")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Method, optimal, "optimal")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Method, isodata, "isodata")->Unit(benchmark::kMillisecond);

}  // namespace
