#include "scene.hpp"

#include "keyscope/render/skeleton_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace keyscope::viewer {

Rgba error_colour(float error_cm, float full_scale_cm) {
  const glm::vec3 c = render::error_color(full_scale_cm > 0.0f ? error_cm / full_scale_cm : 1.0f);
  return {c.r, c.g, c.b, 1.0f};
}

Rgba original_colour() { return {0.72f, 0.76f, 0.82f, 1.0f}; }

Rgba cluster_colour(int cluster) {
  // A fixed qualitative palette (Tableau 10), repeated: neighbouring clusters always differ.
  static constexpr std::array<Rgba, 10> palette{{
      {0.306f, 0.475f, 0.655f, 1.0f}, {0.949f, 0.557f, 0.169f, 1.0f},
      {0.882f, 0.341f, 0.349f, 1.0f}, {0.463f, 0.718f, 0.698f, 1.0f},
      {0.349f, 0.631f, 0.310f, 1.0f}, {0.929f, 0.788f, 0.282f, 1.0f},
      {0.690f, 0.478f, 0.631f, 1.0f}, {1.000f, 0.616f, 0.655f, 1.0f},
      {0.612f, 0.459f, 0.373f, 1.0f}, {0.729f, 0.690f, 0.675f, 1.0f},
  }};
  if (cluster < 0) return {0.5f, 0.5f, 0.5f, 1.0f};
  return palette[static_cast<std::size_t>(cluster) % palette.size()];
}

void clip_bounds(const LoadedClip& clip, Eigen::Vector3f& box_min, Eigen::Vector3f& box_max) {
  if (clip.bounds_known) {
    box_min = clip.bounds_min;
    box_max = clip.bounds_max;
    return;
  }
  measure_clip_bounds(clip, box_min, box_max);
}

void measure_clip_bounds(const LoadedClip& clip, Eigen::Vector3f& box_min, Eigen::Vector3f& box_max) {
  analysis::measure_bounds(clip.positions, box_min, box_max);
}

float side_by_side_spacing(const LoadedClip& clip) {
  if (clip.positions.rows() == 0 || clip.positions.cols() < 3) return 1.0f;
  // Frame 0's skeleton is steadier than the whole clip's box (a walk spans metres).
  const float metres = static_cast<float>(clip.units_to_cm / 100.0);
  render::Bounds first;
  for (Eigen::Index c = 0; c + 2 < clip.positions.cols(); c += 3) {
    const glm::vec3 p(static_cast<float>(clip.positions(0, c)), static_cast<float>(clip.positions(0, c + 1)),
                      static_cast<float>(clip.positions(0, c + 2)));
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) first.add(p * metres);
  }
  const float gap = render::side_by_side_offset(first, metres).x;
  return gap > 0.0f ? gap : 1.0f;
}

namespace {

SkeletonDraw skeleton_at(const LoadedClip& clip, const PositionMatrix& positions, int frame,
                         const Eigen::Vector3f& offset) {
  SkeletonDraw draw;
  const int points = clip.point_count();
  draw.parents = clip.point_parents;
  draw.points.resize(points);
  draw.point_colours.assign(points, original_colour());
  if (frame < 0 || frame >= positions.rows() || positions.cols() < 3 * points) return draw;
  for (int i = 0; i < points; ++i)
    draw.points[i] = Eigen::Vector3d(positions(frame, 3 * i), positions(frame, 3 * i + 1),
                                     positions(frame, 3 * i + 2)).cast<float>() + offset;
  return draw;
}

}  // namespace

Scene build_scene(const ViewerState& state, const render::OrbitCamera& camera, const SceneOptions& options) {
  Scene scene;
  scene.camera = camera;
  const LoadedClip* clip = state.clip();
  if (!clip || clip->frame_count() == 0) return scene;
  scene.units_to_cm = static_cast<float>(clip->units_to_cm);
  Eigen::Vector3f lo, hi;
  clip_bounds(*clip, lo, hi);
  scene.ground_height = lo.y();

  const int frame = state.frame();
  const PositionMatrix& recon = state.extraction().reconstruction();
  const bool have_recon = options.reconstruction_view != ReconstructionView::Off &&
                          recon.rows() == clip->positions.rows() &&
                          recon.cols() == clip->positions.cols();
  const float spacing = side_by_side_spacing(*clip);
  const Eigen::Vector3f shift(0.5f * spacing, 0.0f, 0.0f);
  const bool side = have_recon && options.reconstruction_view == ReconstructionView::SideBySide;

  SkeletonDraw original = skeleton_at(*clip, clip->positions, frame, side ? Eigen::Vector3f(-shift) : Eigen::Vector3f::Zero());
  if (have_recon && options.reconstruction_view == ReconstructionView::Overlay) {
    // Overlaid: the original fades so the coloured reconstruction reads on top of it.
    for (auto& c : original.point_colours) c[3] = 0.35f;
  }
  scene.skeletons.push_back(std::move(original));

  if (have_recon) {
    SkeletonDraw rebuilt = skeleton_at(*clip, recon, frame, side ? shift : Eigen::Vector3f::Zero());
    const float to_cm = static_cast<float>(clip->units_to_cm);
    for (int i = 0; i < clip->point_count(); ++i) {
      const Eigen::Vector3d a(clip->positions(frame, 3 * i), clip->positions(frame, 3 * i + 1),
                              clip->positions(frame, 3 * i + 2));
      const Eigen::Vector3d b(recon(frame, 3 * i), recon(frame, 3 * i + 1), recon(frame, 3 * i + 2));
      rebuilt.point_colours[i] = error_colour(static_cast<float>((a - b).norm()) * to_cm, options.error_full_scale_cm);
    }
    scene.skeletons.push_back(std::move(rebuilt));
  }
  return scene;
}

}  // namespace keyscope::viewer
