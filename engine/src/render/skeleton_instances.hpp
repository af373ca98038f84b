#pragma once
// The renderer's instances (no GL): the skeletons of a frame turned into the bones' tapered
// tubes and the joints' spheres skeleton.vert and joint.vert draw, with their radii, colours and
// the bounds each figure can draw in, and the bones that cast the shadow. skeleton_renderer.cpp
// uploads and draws them. Not public: tests reach it with engine/src/render on their include
// path.

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "keyscope/render/camera.hpp"
#include "keyscope/render/skeleton_renderer.hpp"

namespace keyscope::render::detail {

// One bone (tube mesh) or joint (sphere impostor, start == end), matching skeleton.vert's and
// joint.vert's i_* attributes.
struct Instance {
  glm::vec4 start;  // centre in metres, radius
  glm::vec4 end;
  glm::vec4 color;  // linear RGB, opacity
};
static_assert(sizeof(Instance) == 48);

// Bones whose projected radius is below this many pixels get the coarse tube (8 sides, not
// 14): on a tube that thin the shading of the two looks the same.
constexpr float kCoarseBelowPixels = 5.0f;

// The inverse of skeleton.frag's output curve (gamma 2), so a colour given is the colour a lit
// surface facing the light shows.
glm::vec3 srgb_to_linear(const glm::vec3& c);

// Bones (tubes) and joints (sphere impostors) of one kind, opaque figures or see-through ghosts.
struct InstanceGroup {
  std::vector<Instance> bones;  // after split_by_size: the fine_bones large ones first
  std::vector<Instance> joints;
  std::size_t fine_bones = 0;
  std::size_t size() const { return bones.size() + joints.size(); }
  bool empty() const { return size() == 0; }
};

// A frame's instances, rebuilt every frame into the same vectors: no allocation once the
// skeletons have been seen.
class SkeletonInstances {
 public:
  void clear();
  // The bones and joints of one skeleton, in metres (offset added, then scaled), into the opaque
  // group or, below full opacity, the ghosts'. Radii follow the skeleton's longest bone (so a
  // figure keeps its thickness when it crouches), bones taper from parent to child, bones of
  // zero length are only a joint.
  void add_skeleton(const SkeletonDraw& draw, float metres_per_unit);
  // Puts the bones that are thick on screen first in each group (fine_bones of them: at least
  // kCoarseBelowPixels of radius at `pixels_per_unit_at_depth_1` / depth). std::partition: no
  // allocation, the same order for the same input.
  void split_by_size(const glm::mat4& view, float pixels_per_unit_at_depth_1);

  InstanceGroup opaque;
  InstanceGroup ghosts;
  std::vector<Instance> casters;         // the bones of the skeletons that cast a shadow
  std::vector<std::size_t> caster_ends;  // casters of each such skeleton: [previous end, end)
  std::vector<Bounds> figure_bounds;     // each skeleton's, in metres: where it can draw

 private:
  std::vector<glm::vec3> scaled_;
  std::vector<float> joint_radius_;
};

}  // namespace keyscope::render::detail
