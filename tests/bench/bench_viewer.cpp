// The viewer's weight-change update without GL: what ViewerState::set_joint_weight
// costs on 01_03 (4511 frames) through the library bridge — the extraction, the reconstruction,
// its forward kinematics and the error curves that the timeline shows in the same frame. The
// extraction alone is BM_Isodata_01_03 (bench_extract.cpp): the ratio of the two is the
// viewer's own overhead. The window's whole frame is measured by
// `keyscope view FILE --bench-frames N --bench-weight-changes M` (docs/viewer.md).
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

#include "viewer/library_bridge.hpp"
#include "viewer/viewer_state.hpp"

namespace kv = keyscope::viewer;

namespace {

void BM_ViewerWeightChange_01_03(benchmark::State& state) {
  kv::ViewerState viewer(kv::load_clip_file, kv::library_extractor());
  if (!viewer.open(std::string(KEYSCOPE_CMU_DIR) + "/01_03.bvh")) throw std::runtime_error(viewer.load_error());
  // The slider of the first joint that turns, down to half and back, as a user drags it: every
  // change moves keys (checked below), so no run is a no-op.
  const int joint = kv::first_turning_joint(viewer.clip()->motion);
  if (joint < 0) throw std::runtime_error("01_03 has no turning joint");
  const double weight = viewer.request().joint_weights.at(static_cast<std::size_t>(joint));
  bool halved = false;
  std::size_t moved = 0;
  for (auto _ : state) {
    halved = !halved;
    viewer.set_joint_weight(joint, halved ? weight * 0.5 : weight);
    moved += viewer.added_keys().size() + viewer.removed_keys().size();
    benchmark::DoNotOptimize(viewer.extraction().frame_error_cm.data());
  }
  if (moved == 0) state.SkipWithError("no weight change moved a key");
  state.counters["keys"] = static_cast<double>(viewer.extraction().keys.size());
  state.counters["keys_moved_per_change"] =
      static_cast<double>(moved) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ViewerWeightChange_01_03)->Unit(benchmark::kMillisecond);

}  // namespace
