// The viewport's cost under llvmpipe (OSMesa) at 1280x720 on CMU 01_03 (4511 frames), playing:
// every iteration draws the next frame and waits for GL to finish. BM_RenderViewerViewport01_03
// is the viewer's case: its 665x490 viewport inside the 1280x720 window, original and
// reconstruction side by side.
//
// Time is the process's CPU time per frame (UseManualTime): llvmpipe renders on worker
// threads, and on a shared machine wall time mostly measures the other processes; CPU time is
// the work, which on an idle 2-core machine takes about half as long in wall time. wall_ms is
// the wall time too. x_baseline divides by a bare clear + finish of the same framebuffer
// measured first in the same run (llvmpipe's fixed cost per frame).
//   build/tests/render/keyscope_bench_render
#include <benchmark/benchmark.h>

#include <time.h>

#include <array>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/render/gl.hpp"
#include "keyscope/render/motion_pose.hpp"
#include "keyscope/render/offscreen_context.hpp"
#include "keyscope/render/skeleton_renderer.hpp"

namespace {

using namespace keyscope;

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

double process_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

struct Playing {
  motion::Clip clip;
  motion::PositionMatrix positions;
  render::OffscreenContext context{kWidth, kHeight};
  std::unique_ptr<render::SkeletonRenderer> renderer;
  render::MotionPose original;
  render::MotionPose second;
  std::vector<glm::vec3> colours;
  render::SceneOptions scene;
  render::OrbitCamera camera;
  int frame = 0;
  double baseline_cpu_seconds = 0.0;

  Playing() {
    auto result = motion::read_bvh_file(std::string(KEYSCOPE_CMU_DIR) + "/01_03.bvh");
    if (!result.ok()) throw std::runtime_error("01_03.bvh: " + result.error->message);
    clip = std::move(*result.clip);
    positions = motion::world_positions_all_frames(clip);
    renderer = std::make_unique<render::SkeletonRenderer>();
    scene.metres_per_unit = render::metres_per_unit(clip);
    original.set_from_positions(clip, positions, 0);
    colours.assign(clip.joints.size(), glm::vec3(0.9f, 0.6f, 0.2f));
    camera.frame(render::skeleton_bounds(original.draw(), scene.metres_per_unit), 16.0f / 9.0f);
  }
};

Playing& playing() {
  static Playing instance;
  instance.context.make_current();
  return instance;
}

// Runs `body` per iteration, timing it in process CPU seconds; reports wall_ms and x_baseline.
template <typename Body>
void measure(benchmark::State& state, Playing& p, Body&& body, bool is_baseline = false) {
  double cpu_total = 0.0;
  double wall_total = 0.0;
  for (auto _ : state) {
    const double cpu_start = process_cpu_seconds();
    const auto wall_start = std::chrono::steady_clock::now();
    body();
    glFinish();
    const double cpu = process_cpu_seconds() - cpu_start;
    state.SetIterationTime(cpu);
    cpu_total += cpu;
    wall_total += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  }
  const double iterations = static_cast<double>(state.iterations());
  if (is_baseline) p.baseline_cpu_seconds = cpu_total / iterations;
  state.counters["wall_ms"] = wall_total / iterations * 1e3;
  if (p.baseline_cpu_seconds > 0.0) state.counters["x_baseline"] = cpu_total / iterations / p.baseline_cpu_seconds;
}

void BM_RenderBaselineClearFinish(benchmark::State& state) {
  Playing& p = playing();
  measure(
      state, p,
      [] {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      },
      true);
}
BENCHMARK(BM_RenderBaselineClearFinish)->Unit(benchmark::kMillisecond)->UseManualTime();

// Arg: 1 skeleton, 2 (the reconstruction beside it, error-coloured) or 3 (overlaid as a ghost).
void BM_RenderViewport01_03(benchmark::State& state) {
  Playing& p = playing();
  const auto mode = state.range(0);
  measure(state, p, [&p, mode] {
    p.frame = (p.frame + 1) % p.clip.frame_count;
    p.original.set_from_positions(p.clip, p.positions, p.frame);
    std::array<render::SkeletonDraw, 2> draws{p.original.draw(), {}};
    if (mode >= 2) {
      p.second.set_from_positions(p.clip, p.positions, (p.frame + 30) % p.clip.frame_count);
      draws[1] = p.second.draw();
      draws[1].bone_colors = p.colours;
      draws[1].joints_follow_bone_colors = true;
      if (mode == 2) {
        draws[1].offset = render::side_by_side_offset(render::skeleton_bounds(draws[0], p.scene.metres_per_unit),
                                                      p.scene.metres_per_unit);
      } else {
        draws[1].opacity = 0.45f;
      }
    }
    p.camera.follow(draws[0].joints[0] * p.scene.metres_per_unit);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    p.renderer->render({0, 0, kWidth, kHeight}, p.camera, p.scene,
                       std::span<const render::SkeletonDraw>(draws.data(), mode >= 2 ? 2 : 1));
  });
}
BENCHMARK(BM_RenderViewport01_03)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->UseManualTime();

// The viewer's viewport (the hole its panels leave in a 1280x720 window) with the original and
// a stand-in reconstruction (30 frames on, error-coloured) side by side, framed once like the
// viewer's frame-the-skeleton, then following the root.
void BM_RenderViewerViewport01_03(benchmark::State& state) {
  Playing& p = playing();
  const render::Viewport viewport{283, 200, 665, 490};
  const auto pair = [&p] {
    p.original.set_from_positions(p.clip, p.positions, p.frame);
    p.second.set_from_positions(p.clip, p.positions, (p.frame + 30) % p.clip.frame_count);
    std::array<render::SkeletonDraw, 2> draws{p.original.draw(), p.second.draw()};
    draws[1].bone_colors = p.colours;
    draws[1].joints_follow_bone_colors = true;
    draws[1].offset = render::side_by_side_offset(render::skeleton_bounds(draws[0], p.scene.metres_per_unit),
                                                  p.scene.metres_per_unit);
    return draws;
  };
  render::OrbitCamera camera;
  {
    const auto draws = pair();
    render::Bounds box = render::skeleton_bounds(draws[0], p.scene.metres_per_unit);
    box.add(render::skeleton_bounds(draws[1], p.scene.metres_per_unit));
    camera.frame(box, viewport.aspect());
  }
  measure(state, p, [&] {
    p.frame = (p.frame + 1) % p.clip.frame_count;
    const auto draws = pair();
    camera.follow(draws[0].joints[0] * p.scene.metres_per_unit);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    p.renderer->render(viewport, camera, p.scene, draws);
  });
}
BENCHMARK(BM_RenderViewerViewport01_03)->Unit(benchmark::kMillisecond)->UseManualTime();

}  // namespace
