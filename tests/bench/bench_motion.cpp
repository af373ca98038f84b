// The motion model's speed, against Assimp's BVH import of the same bytes in the same run.
// Target (issue 2): read_bvh at least 10x faster than Assimp on 01_03.bvh (4511 frames).
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/bvh_writer.hpp"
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
BENCHMARK(BM_Parse01_03_KeyScope)->Unit(benchmark::kMillisecond);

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
BENCHMARK(BM_Parse01_03_Assimp)->Unit(benchmark::kMillisecond);

void BM_ForwardKinematicsAllFrames01_03(benchmark::State& state) {
  const keyscope::motion::Clip& clip = clip_01_03();
  for (auto _ : state) {
    keyscope::motion::PositionMatrix positions = keyscope::motion::world_positions_all_frames(clip);
    benchmark::DoNotOptimize(positions.data());
  }
  state.SetItemsProcessed(state.iterations() * clip.frame_count);
}
BENCHMARK(BM_ForwardKinematicsAllFrames01_03)->Unit(benchmark::kMillisecond);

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
