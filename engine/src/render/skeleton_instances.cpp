// A frame's skeletons as the renderer's instances (skeleton_instances.hpp).
#include "skeleton_instances.hpp"

#include <algorithm>
#include <cstddef>

namespace keyscope::render::detail {

glm::vec3 srgb_to_linear(const glm::vec3& c) {
  const glm::vec3 clamped = glm::clamp(c, 0.0f, 1.0f);
  return clamped * clamped;
}

void SkeletonInstances::clear() {
  for (InstanceGroup* group : {&opaque, &ghosts}) {
    group->bones.clear();
    group->joints.clear();
  }
  casters.clear();
  caster_ends.clear();
  figure_bounds.clear();
}

void SkeletonInstances::add_skeleton(const SkeletonDraw& draw, float metres_per_unit) {
  const std::size_t count = std::min(draw.joints.size(), draw.parents.size());
  if (count == 0) return;
  scaled_.resize(count);
  for (std::size_t j = 0; j < count; ++j) scaled_[j] = (draw.joints[j] + draw.offset) * metres_per_unit;

  // Radii from the longest bone, which stays the same in every frame (bones are rigid): the
  // figure keeps its thickness when it crouches. Short bones (fingers) get thinner ones.
  float longest = 0.0f;
  for (std::size_t j = 0; j < count; ++j) {
    const int parent = draw.parents[j];
    if (parent >= 0 && static_cast<std::size_t>(parent) < count) {
      longest = std::max(longest, glm::distance(scaled_[j], scaled_[static_cast<std::size_t>(parent)]));
    }
  }
  if (longest <= 0.0f) longest = 0.3f;
  const float base = 0.1f * longest * std::max(draw.thickness, 0.05f);
  constexpr float kTaper = 0.62f;

  const float opacity = std::clamp(draw.opacity, 0.0f, 1.0f);
  InstanceGroup& out = opacity < 0.999f ? ghosts : opaque;
  const bool has_colors = draw.bone_colors.size() >= count;
  const glm::vec4 default_bone(srgb_to_linear(draw.bone_color), opacity);
  const glm::vec4 default_joint(srgb_to_linear(draw.joint_color), opacity);

  joint_radius_.assign(count, 0.0f);
  const std::size_t first = out.bones.size();
  for (std::size_t j = 0; j < count; ++j) {
    const int parent = draw.parents[j];
    if (parent < 0 || static_cast<std::size_t>(parent) >= count) continue;
    const auto p = static_cast<std::size_t>(parent);
    const float length = glm::distance(scaled_[j], scaled_[p]);
    if (length < 1e-5f) continue;  // zero-length bones (CMU's hip joints) are just a joint
    const float start_radius = std::min(base, 0.32f * length);
    const float end_radius = start_radius * kTaper;
    joint_radius_[p] = std::max(joint_radius_[p], start_radius);
    joint_radius_[j] = std::max(joint_radius_[j], end_radius);
    const glm::vec4 color = has_colors ? glm::vec4(srgb_to_linear(draw.bone_colors[j]), opacity) : default_bone;
    out.bones.push_back({glm::vec4(scaled_[p], start_radius), glm::vec4(scaled_[j], end_radius), color});
  }
  // Bones cast the shadow; the joints' spheres hardly add to it and would double its cost.
  if (draw.cast_shadow && out.bones.size() > first) {
    casters.insert(casters.end(), out.bones.begin() + static_cast<std::ptrdiff_t>(first), out.bones.end());
    caster_ends.push_back(casters.size());
  }
  // The figure's bounds: its joint spheres, which hold every bone's end spheres (1.3 times their
  // radius at least), so the tapered cones between them too.
  Bounds bounds;
  for (std::size_t j = 0; j < count; ++j) {
    const float radius = std::max(joint_radius_[j] * 1.3f, base * 0.45f);
    glm::vec4 color = default_joint;
    if (draw.joints_follow_bone_colors && has_colors) color = glm::vec4(srgb_to_linear(draw.bone_colors[j]), opacity);
    out.joints.push_back({glm::vec4(scaled_[j], radius), glm::vec4(scaled_[j], radius), color});
    bounds.add(scaled_[j] - radius);
    bounds.add(scaled_[j] + radius);
  }
  figure_bounds.push_back(bounds);
}

void SkeletonInstances::split_by_size(const glm::mat4& view, float pixels_per_unit_at_depth_1) {
  const auto depth = [&view](const glm::vec4& point) {
    return -(view * glm::vec4(glm::vec3(point), 1.0f)).z;  // along the view direction
  };
  const auto thick = [&](const Instance& bone) {
    const float nearest = std::min(depth(bone.start), depth(bone.end));
    if (nearest <= 1e-3f) return true;
    return std::max(bone.start.w, bone.end.w) * pixels_per_unit_at_depth_1 / nearest >= kCoarseBelowPixels;
  };
  for (InstanceGroup* group : {&opaque, &ghosts}) {
    const auto thick_end = std::partition(group->bones.begin(), group->bones.end(), thick);
    group->fine_bones = static_cast<std::size_t>(thick_end - group->bones.begin());
  }
}

}  // namespace keyscope::render::detail
