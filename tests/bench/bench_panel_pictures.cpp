// The viewer's panel pictures (app/viewer/panel_pictures.hpp): rasterizing the timeline's data
// layer at 1280x720's size with 01_03's counts (183 keys, ~100 added and removed, ~180 cluster
// runs), as a weight change does once per change, and the tiled cache's comparison after it.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "viewer/panel_pictures.hpp"

namespace {

namespace kv = keyscope::viewer;

// A weight change's picture: `shift` moves the keys and the curve as a new extraction would.
// The counts are 01_03's (183 keys, 100 added and removed, 180 cluster runs) unless given.
kv::TimelinePictureInput weight_change_input(int shift, int keys = 183, int changes = 100, int runs = 180) {
  kv::TimelinePictureInput in;
  in.width = 1200;
  in.height = 141;
  in.background = {30, 32, 36, 255};
  in.grid_colour = {50, 53, 60, 255};
  in.grid_y0 = 0.5f;
  in.grid_y1 = 77.5f;
  for (int x = 0; x < 1200; x += 53) in.grid_x.push_back(static_cast<float>(x) + 0.5f);
  in.curve_colour = {250, 170, 60, 255};
  in.curve_y.resize(1200);
  for (std::size_t c = 0; c < in.curve_y.size(); ++c) {
    const double t = static_cast<double>(c + static_cast<std::size_t>(shift)) * 0.05;
    in.curve_y[c] = static_cast<float>(75.0 - 60.0 * std::fabs(std::sin(t) * std::sin(0.13 * t)));
  }
  for (int k = 0; k < runs; ++k)
    in.strip.push_back({static_cast<float>(k * 1200 / runs), static_cast<float>((k + 1) * 1200 / runs),
                        {static_cast<std::uint8_t>(40 * (k % 6)), 120, 200, 255}});
  in.strip_y0 = 125;
  in.strip_y1 = 137;
  for (int k = 0; k < keys; ++k) in.keys.push_back({static_cast<float>((k * 6563 + shift * 7) % 1200) + 0.3f, {200, 120, 90, 255}});
  in.key_top = 80;
  in.key_bottom = 93;
  for (int k = 0; k < changes; ++k) {
    in.removed_x.push_back(static_cast<float>((k * 4217 + shift * 11) % 1200) + 0.5f);
    in.added_left.push_back(static_cast<float>((k * 3319 + shift * 13) % 1200));
  }
  in.diff_y0 = 96.5f;
  in.diff_y1 = 106.5f;
  in.added_top = 99;
  in.removed_colour = {240, 80, 80, 255};
  in.added_colour = {90, 220, 120, 255};
  return in;
}

void BM_RasterizeTimelinePicture(benchmark::State& state) {
  const kv::TimelinePictureInput in = weight_change_input(0);
  for (auto _ : state) benchmark::DoNotOptimize(kv::rasterize_timeline(in));
}
BENCHMARK(BM_RasterizeTimelinePicture)->Unit(benchmark::kMillisecond);

// The frame that swaps a weight change's result in on the 100k-frame clip
// (scripts/make-long-clip.sh): 4001 keys, 2940 of them added and as many removed, 1200 runs.
void BM_RasterizeTimelinePicture_LongClip(benchmark::State& state) {
  const kv::TimelinePictureInput in = weight_change_input(0, 4001, 2940, 1200);
  for (auto _ : state) benchmark::DoNotOptimize(kv::rasterize_timeline(in));
}
BENCHMARK(BM_RasterizeTimelinePicture_LongClip)->Unit(benchmark::kMillisecond);

// The same frame when the run thread prepared the picture (ViewerState::prepared_pictures):
// the panel's input compared with the prepared one, the picture copied and its tiles compared
// with the one shown (two results in turn, each a weight change's).
void BM_InstallPreparedTimelinePicture_LongClip(benchmark::State& state) {
  std::vector<kv::PreparedTimelinePicture> prepared(2);
  for (int i = 0; i < 2; ++i) {
    prepared[i].input = weight_change_input(i, 4001, 2940, 1200);
    prepared[i].picture = kv::rasterize_timeline(prepared[i].input);
  }
  kv::TimelinePicture cache;
  kv::update_picture(cache, prepared[1].input);
  int next = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kv::update_picture(cache, prepared[next].input, &prepared[next]));
    next = 1 - next;
  }
  if (cache.rasterize_count != 1) state.SkipWithError("a prepared picture was rasterized again");
}
BENCHMARK(BM_InstallPreparedTimelinePicture_LongClip)->Unit(benchmark::kMillisecond);

// What a weight-change frame pays: a new input rasterized and compared tile by tile.
void BM_UpdateTimelinePictureOnAWeightChange(benchmark::State& state) {
  const kv::TimelinePictureInput inputs[2] = {weight_change_input(0), weight_change_input(1)};
  kv::TimelinePicture cache;
  int turn = 0;
  for (auto _ : state) benchmark::DoNotOptimize(kv::update_picture(cache, inputs[turn++ % 2]));
}
BENCHMARK(BM_UpdateTimelinePictureOnAWeightChange)->Unit(benchmark::kMillisecond);

}  // namespace
