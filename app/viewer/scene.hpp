#pragma once
// What the viewport draws for the current state: which skeletons (the original, the
// reconstruction beside it or over it), where, and in which colours. Pure logic: the window and
// `keyscope render` hand the same Scene to the GL renderer, and tests check it without pixels.

#include <Eigen/Core>

#include <array>
#include <vector>

#include "keyscope/render/camera.hpp"
#include "viewer_state.hpp"

namespace keyscope::viewer {

using Rgba = std::array<float, 4>;

enum class ReconstructionView { Off, SideBySide, Overlay };

struct SkeletonDraw {
  std::vector<Eigen::Vector3f> points;  // world positions of this frame, offset applied
  std::vector<int> parents;             // -1 for a root
  std::vector<Rgba> point_colours;      // a bone takes its child point's colour
};

struct Scene {
  std::vector<SkeletonDraw> skeletons;
  render::OrbitCamera camera;  // the engine's (metres, radians)
  float ground_height = 0.0f;  // lowest point of the clip
  float units_to_cm = 1.0f;
};

struct SceneOptions {
  ReconstructionView reconstruction_view = ReconstructionView::SideBySide;
  float error_full_scale_cm = 10.0f;  // the position error that colours a bone fully red
};

// The colour of a position error: the renderer's ramp (render::error_color, green at 0, yellow,
// red at full scale and above), opaque.
Rgba error_colour(float error_cm, float full_scale_cm);

// Original skeleton colour, and the palette the clusters use everywhere (timeline, strip, table).
Rgba original_colour();
Rgba cluster_colour(int cluster);

// Distance between the two skeletons of the side-by-side view, in the clip's units: the
// renderer's side_by_side_offset for the first frame's skeleton.
float side_by_side_spacing(const LoadedClip& clip);

Scene build_scene(const ViewerState& state, const render::OrbitCamera& camera, const SceneOptions& options);

// The bounding box of the clip over all frames (for framing and the ground): the loader's
// measurement when it has one (LoadedClip::bounds_known), else measure_clip_bounds.
void clip_bounds(const LoadedClip& clip, Eigen::Vector3f& box_min, Eigen::Vector3f& box_max);
// One pass over every point of every frame (the loader runs it once per clip).
void measure_clip_bounds(const LoadedClip& clip, Eigen::Vector3f& box_min, Eigen::Vector3f& box_max);

}  // namespace keyscope::viewer
