// The motion model's speed, against Assimp's BVH import of the same bytes in the same run.
// Target: read_bvh at least 10x faster than Assimp on 01_03.bvh (4511 frames).
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bvh_reader_detail.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/bvh_writer.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/motion/forward_kinematics.hpp"

namespace {

const std::string& clip_text_01_03() {
  static const std::string text = [] {
    std::ifstream file(std::string(KEYSCOPE_CMU_DIR) + "/01_03.bvh", std::ios::binary);
    if (!file) throw std::runtime_error("missing " KEYSCOPE_CMU_DIR "/01_03.bvh");
    std::ostringstream bytes;
    bytes << file.rdbuf();
    return bytes.str();
  }();
  return text;
}

const keyscope::motion::Clip& clip_01_03() {
  static const keyscope::motion::Clip clip = *keyscope::motion::read_bvh(clip_text_01_03(), "01_03.bvh").clip;
  return clip;
}

void set_bytes(benchmark::State& state, std::size_t bytes) {
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}

void BM_Parse01_03_KeyScope(benchmark::State& state) {
  const std::string& text = clip_text_01_03();
  for (auto _ : state) {
    keyscope::motion::BvhReadResult result = keyscope::motion::read_bvh(text, "01_03.bvh");
    if (!result.ok()) state.SkipWithError("read_bvh failed");
    benchmark::DoNotOptimize(result.clip->values.data());
  }
  set_bytes(state, text.size());
}
// Wall time (UseRealTime): read_bvh reads 01_03's rows on two threads, and the CPU time of this
// one would leave the helper's half out.
BENCHMARK(BM_Parse01_03_KeyScope)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same reading kept on one thread (the two-thread path off): the SSE2 rows alone.
void BM_Parse01_03_KeyScopeOneThread(benchmark::State& state) {
  const std::string& text = clip_text_01_03();
  const keyscope::motion::detail::RowReading one_thread{true, text.size() + 1};
  for (auto _ : state) {
    keyscope::motion::BvhReadResult result = keyscope::motion::detail::read_bvh_with(text, "01_03.bvh", {}, one_thread);
    if (!result.ok()) state.SkipWithError("read_bvh failed");
    benchmark::DoNotOptimize(result.clip->values.data());
  }
  set_bytes(state, text.size());
}
BENCHMARK(BM_Parse01_03_KeyScopeOneThread)->Unit(benchmark::kMillisecond)->UseRealTime();

// The baseline: Assimp's own BVH loader on the same bytes, from memory, no post-processing.
void BM_Parse01_03_Assimp(benchmark::State& state) {
  const std::string& text = clip_text_01_03();
  for (auto _ : state) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFileFromMemory(text.data(), text.size(), 0, "bvh");
    if (scene == nullptr || scene->mNumAnimations == 0) state.SkipWithError(importer.GetErrorString());
    benchmark::DoNotOptimize(scene);
  }
  set_bytes(state, text.size());
}
BENCHMARK(BM_Parse01_03_Assimp)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ForwardKinematicsAllFrames01_03(benchmark::State& state) {
  const keyscope::motion::Clip& clip = clip_01_03();
  for (auto _ : state) {
    keyscope::motion::PositionMatrix positions = keyscope::motion::world_positions_all_frames(clip);
    benchmark::DoNotOptimize(positions.data());
  }
  state.SetItemsProcessed(state.iterations() * clip.frame_count);
}
BENCHMARK(BM_ForwardKinematicsAllFrames01_03)->Unit(benchmark::kMillisecond);

// The linear reconstruction's positions on one thread, keys every 25 frames (about ISODATA's
// count on 01_03): Arg 0 is the direct path (FK of every frame of the reconstructed channel
// matrix, a sincos per channel per frame), the baseline of the same run; Arg 1 the recurrence
// of motion::linear_reconstruction_positions (what keyscope extract and the viewer use).
void BM_LinearReconstructionPositions01_03(benchmark::State& state) {
  const keyscope::motion::Clip& clip = clip_01_03();
  const keyscope::base::ChannelMatrix original = clip.motion();
  keyscope::base::KeySet keys;
  for (int f = 0; f < clip.frame_count; f += 25) keys.push_back(f);
  if (keys.back() != clip.frame_count - 1) keys.push_back(clip.frame_count - 1);
  std::vector<int> segments, inside;
  for (std::size_t s = 0; s + 1 < keys.size(); ++s) {
    segments.push_back(static_cast<int>(s));
    for (int f = keys[s] + 1; f < keys[s + 1]; ++f) inside.push_back(f);
  }
  const keyscope::base::ChannelMatrix rebuilt =
      keyscope::extract::reconstruct(keyscope::base::MotionData{original, {}, clip.frame_time}, keys);
  keyscope::motion::PositionMatrix positions(clip.frame_count, 3 * static_cast<Eigen::Index>(clip.joints.size()));
  for (auto _ : state) {
    if (state.range(0) == 0) {
      keyscope::motion::world_positions_of_frames(clip, rebuilt, inside, positions);
    } else {
      keyscope::motion::linear_reconstruction_positions(clip, original, keys, segments, positions);
    }
    benchmark::DoNotOptimize(positions.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(inside.size()));
}
BENCHMARK(BM_LinearReconstructionPositions01_03)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Write01_03(benchmark::State& state) {
  const keyscope::motion::Clip& clip = clip_01_03();
  for (auto _ : state) {
    std::string text = keyscope::motion::write_bvh(clip);
    benchmark::DoNotOptimize(text.data());
  }
  state.SetItemsProcessed(state.iterations() * clip.frame_count);
}
BENCHMARK(BM_Write01_03)->Unit(benchmark::kMillisecond);

}  // namespace
