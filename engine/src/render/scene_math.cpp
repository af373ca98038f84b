// The renderer's helpers that need no GL (keyscope_render_scene): bounds of a skeleton, the
// side-by-side offset, the error colour ramp.
#include <algorithm>
#include <cmath>

#include "keyscope/render/skeleton_renderer.hpp"

namespace keyscope::render {

Bounds skeleton_bounds(const SkeletonDraw& skeleton, float metres_per_unit) {
  Bounds box;
  for (const glm::vec3& joint : skeleton.joints) box.add((joint + skeleton.offset) * metres_per_unit);
  return box;
}

glm::vec3 side_by_side_offset(const Bounds& first, float metres_per_unit) {
  if (first.empty() || metres_per_unit <= 0.0f) return glm::vec3(0.0f);
  const glm::vec3 size = first.size();
  const float gap = std::max({size.x, size.z, size.y * 0.45f}) + size.y * 0.15f;
  return glm::vec3(gap / metres_per_unit, 0.0f, 0.0f);
}

glm::vec3 error_color(float normalised_error) {
  const float t = std::clamp(std::isfinite(normalised_error) ? normalised_error : 1.0f, 0.0f, 1.0f);
  const glm::vec3 green(0.30f, 0.78f, 0.42f);
  const glm::vec3 yellow(0.98f, 0.82f, 0.25f);
  const glm::vec3 red(0.90f, 0.22f, 0.20f);
  return t < 0.5f ? glm::mix(green, yellow, t * 2.0f) : glm::mix(yellow, red, (t - 0.5f) * 2.0f);
}

}  // namespace keyscope::render
